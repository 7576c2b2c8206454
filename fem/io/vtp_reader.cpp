// VTK XML PolyData reader (see the header). Raw appended data is not XML, so it is cut
// from the text before parsing (it always comes last, after every line that messages
// refer to) and kept aside; the XML tree is then walked piece by piece, and each
// <DataArray> is decoded by vtk_xml_data.hpp into doubles with the line of every value.
#include "fem/io/vtp_reader.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <pugixml.hpp>

#include "fem/core/check.hpp"
#include "fem/io/text_parsing.hpp"
#include "fem/io/vtk_xml_data.hpp"
#include "fem/io/xml_document.hpp"

namespace valveplan::fem {
namespace {

/// A decoded <DataArray>: values in file order and the line of each value.
struct ArrayValues {
  std::string name;
  std::string type;
  int components = 1;
  int line = 0;  ///< of the <DataArray> element
  std::vector<double> values;
  std::vector<int> lines;
};

/// The appended data cut from the text: the bytes after the '_' marker.
struct Appended {
  bool present = false;
  bool base64 = false;
  std::string bytes;
};

/// Cuts "<AppendedData ...>_...</AppendedData>" out of `text` (the element stays, empty).
Appended cut_appended_data(std::string* text) {
  Appended appended;
  const std::size_t tag = text->find("<AppendedData");
  if (tag == std::string::npos) return appended;
  const std::size_t open_end = text->find('>', tag);
  if (open_end == std::string::npos) return appended;
  const std::string open_tag = text->substr(tag, open_end - tag);
  appended.base64 = open_tag.find("\"base64\"") != std::string::npos ||
                    open_tag.find("'base64'") != std::string::npos;
  const std::size_t close = text->rfind("</AppendedData>");
  if (close == std::string::npos || close < open_end) return appended;
  const std::size_t marker = text->find('_', open_end);
  if (marker == std::string::npos || marker > close) return appended;
  appended.present = true;
  appended.bytes = text->substr(marker + 1, close - marker - 1);
  if (appended.base64) {
    // Trailing blanks before the closing tag are not data.
    while (!appended.bytes.empty() &&
           (appended.bytes.back() == '\n' || appended.bytes.back() == '\r' ||
            appended.bytes.back() == ' ' || appended.bytes.back() == '\t'))
      appended.bytes.pop_back();
  }
  text->erase(open_end + 1, close - open_end - 1);
  return appended;
}

class VtpParser {
 public:
  VtpParser(const XmlDocument& xml, Appended appended)
      : xml_(xml), file_(xml.file()), appended_(std::move(appended)) {}

  MeshSource read() {
    const pugi::xml_node root = xml_.document().child("VTKFile");
    if (!root) throw InputError(file_, 1, "not a VTK XML file (no <VTKFile> element)");
    const std::string type = root.attribute("type").value();
    if (type != "PolyData")
      throw InputError(file_, xml_.line_of(root),
                       "VTK XML file of type '" + type + "': only PolyData (.vtp) is supported");
    layout_.header_64 = std::string(root.attribute("header_type").value()) == "UInt64";
    layout_.big_endian = std::string(root.attribute("byte_order").value()) == "BigEndian";
    const std::string compressor = root.attribute("compressor").value();
    if (!compressor.empty()) {
      if (compressor != "vtkZLibDataCompressor")
        throw InputError(file_, xml_.line_of(root),
                         "compressor '" + compressor +
                             "' is not supported (supported: none, vtkZLibDataCompressor)");
      layout_.zlib = true;
    }
    const pugi::xml_node polydata = root.child("PolyData");
    if (!polydata) throw InputError(file_, xml_.line_of(root), "no <PolyData> element");
    out_.file = file_;
    out_.element_word = "cell";
    bool any_piece = false;
    for (pugi::xml_node piece = polydata.child("Piece"); piece;
         piece = piece.next_sibling("Piece")) {
      read_piece(piece);
      any_piece = true;
    }
    if (!any_piece) throw InputError(file_, xml_.line_of(polydata), "no <Piece> in <PolyData>");
    build_sets();
    return std::move(out_);
  }

 private:
  long long count_attribute(const pugi::xml_node& piece, const char* name) const {
    const pugi::xml_attribute attribute = piece.attribute(name);
    if (!attribute) return 0;
    const long long count = parse_integer(attribute.value(), file_, xml_.line_of(piece), name);
    if (count < 0) throw InputError(file_, xml_.line_of(piece), std::string("negative ") + name);
    return count;
  }

  ArrayValues read_array(const pugi::xml_node& element) const {
    ArrayValues array;
    array.line = xml_.line_of(element);
    array.name = element.attribute("Name").value();
    array.type = element.attribute("type").value();
    const std::string components = element.attribute("NumberOfComponents").value();
    if (!components.empty())
      array.components =
          static_cast<int>(parse_integer(components, file_, array.line, "NumberOfComponents"));
    const VtkDataContext where{file_, array.line, "data array '" + array.name + "'"};
    if (array.components < 1)
      throw InputError(file_, array.line, where.what + ": NumberOfComponents must be >= 1");
    if (vtk_type_size(array.type) == 0)
      throw InputError(file_, array.line,
                       where.what + ": unsupported type '" + array.type +
                           "' (supported: Int8 ... UInt64, Float32, Float64)");
    const std::string format = element.attribute("format").value();
    if (format == "ascii") {
      for (const XmlWord& word : xml_.words(element)) {
        array.values.push_back(parse_real(word.text, file_, word.line, "value of " + where.what));
        array.lines.push_back(word.line);
      }
      return array;
    }
    std::string bytes;
    if (format == "binary") {
      bytes = decode_inline_block(xml_.text_of(element), layout_, where);
    } else if (format == "appended") {
      if (!appended_.present)
        throw InputError(file_, array.line,
                         where.what + ": format=\"appended\" but no <AppendedData>");
      const long long offset =
          parse_integer(element.attribute("offset").value(), file_, array.line, "offset");
      bytes = decode_appended_block(appended_.bytes, appended_.base64, offset, layout_, where);
    } else {
      throw InputError(
          file_, array.line,
          where.what + ": unknown format '" + format + "' (expected ascii, binary or appended)");
    }
    array.values = convert_vtk_values(bytes, array.type, layout_, where);
    array.lines.assign(array.values.size(), array.line);
    return array;
  }

  /// The <DataArray Name="name"> child of `parent` (the only one when name is empty).
  pugi::xml_node find_array(const pugi::xml_node& parent, const std::string& name) const {
    for (pugi::xml_node a = parent.child("DataArray"); a; a = a.next_sibling("DataArray"))
      if (name.empty() || name == a.attribute("Name").value()) return a;
    return {};
  }

  void expect_size(const ArrayValues& array, long long expected, const std::string& what) const {
    if (static_cast<long long>(array.values.size()) != expected)
      throw InputError(file_, array.line,
                       what + " has " + std::to_string(array.values.size()) + " values, expected " +
                           std::to_string(expected));
  }

  long long whole(double value, int line, const std::string& what) const {
    if (value != std::round(value) || std::abs(value) > 9e15)
      throw InputError(file_, line, "malformed " + what + " '" + std::to_string(value) + "'");
    return static_cast<long long>(value);
  }

  /// Cells of one section (<Verts>, <Lines>, <Strips>, <Polys>): point lists and lines.
  struct SectionCells {
    std::vector<std::vector<long long>> points;
    std::vector<int> lines;
  };

  SectionCells read_cells(const pugi::xml_node& piece, const char* section, long long count) const {
    SectionCells cells;
    const pugi::xml_node node = piece.child(section);
    if (count == 0) return cells;
    if (!node)
      throw InputError(file_, xml_.line_of(piece),
                       std::string("Number of ") + section + " is " + std::to_string(count) +
                           " but there is no <" + section + "> element");
    const pugi::xml_node connectivity_node = find_array(node, "connectivity");
    const pugi::xml_node offsets_node = find_array(node, "offsets");
    if (!connectivity_node || !offsets_node)
      throw InputError(file_, xml_.line_of(node),
                       std::string("<") + section + "> needs 'connectivity' and 'offsets' arrays");
    const ArrayValues connectivity = read_array(connectivity_node);
    const ArrayValues offsets = read_array(offsets_node);
    expect_size(offsets, count, std::string(section) + " offsets");
    long long begin = 0;
    for (long long c = 0; c < count; ++c) {
      const long long end = whole(offsets.values[c], offsets.lines[c], "offset");
      if (end < begin || end > static_cast<long long>(connectivity.values.size()))
        throw InputError(file_, offsets.lines[c],
                         std::string(section) + " offset " + std::to_string(end) +
                             " is out of order or past the connectivity array (" +
                             std::to_string(connectivity.values.size()) + " entries)");
      std::vector<long long> points;
      for (long long k = begin; k < end; ++k)
        points.push_back(whole(connectivity.values[k], connectivity.lines[k], "point index"));
      cells.points.push_back(std::move(points));
      cells.lines.push_back(begin < end ? connectivity.lines[begin] : offsets.lines[c]);
      begin = end;
    }
    return cells;
  }

  void read_piece(const pugi::xml_node& piece) {
    const long long point_count = count_attribute(piece, "NumberOfPoints");
    const long long verts = count_attribute(piece, "NumberOfVerts");
    const long long lines = count_attribute(piece, "NumberOfLines");
    const long long strips = count_attribute(piece, "NumberOfStrips");
    const long long polys = count_attribute(piece, "NumberOfPolys");
    if (strips > 0)
      throw InputError(file_, xml_.line_of(piece.child("Strips") ? piece.child("Strips") : piece),
                       "triangle strips are not supported: triangulate the surface");
    const int first_point = out_.mesh.node_count();
    const long long first_cell = cell_count_;

    if (point_count > 0) {
      const pugi::xml_node points_node = find_array(piece.child("Points"), "");
      if (!points_node)
        throw InputError(file_, xml_.line_of(piece), "<Piece> without <Points><DataArray>");
      const ArrayValues points = read_array(points_node);
      if (points.components != 3)
        throw InputError(file_, points.line, "Points must have 3 components");
      expect_size(points, 3 * point_count, "Points");
      for (long long i = 0; i < point_count; ++i) {
        out_.mesh.nodes.emplace_back(points.values[3 * i], points.values[3 * i + 1],
                                     points.values[3 * i + 2]);
        out_.nodes.push_back({first_point + i + 1, points.lines[3 * i]});
      }
    }

    // Cells in VTK order: verts, lines, (strips), polys.
    cell_count_ += verts;
    const SectionCells line_cells = read_cells(piece, "Lines", lines);
    const SectionCells poly_cells = read_cells(piece, "Polys", polys);
    std::vector<CellTargets> targets(static_cast<std::size_t>(verts + lines + polys));
    auto check_points = [&](const std::vector<long long>& cell, long long id, int line) {
      for (long long p : cell)
        if (p < 0 || p >= point_count)
          throw InputError(file_, line,
                           "cell " + std::to_string(id) + " references point " + std::to_string(p) +
                               ", which is not defined (points are 0.." +
                               std::to_string(point_count - 1) + ")");
    };
    for (std::size_t c = 0; c < line_cells.points.size(); ++c) {
      const long long id = cell_count_ + static_cast<long long>(c) + 1;
      const std::vector<long long>& cell = line_cells.points[c];
      check_points(cell, id, line_cells.lines[c]);
      if (cell.size() < 2)
        throw InputError(file_, line_cells.lines[c],
                         "cell " + std::to_string(id) + ": a line needs at least 2 points");
      for (std::size_t a = 0; a + 1 < cell.size(); ++a) {
        targets[verts + c].springs.push_back(static_cast<int>(out_.mesh.springs.size()));
        out_.mesh.springs.push_back(
            {first_point + static_cast<int>(cell[a]), first_point + static_cast<int>(cell[a + 1])});
        out_.springs.push_back({id, line_cells.lines[c]});
      }
    }
    cell_count_ += lines;
    for (std::size_t c = 0; c < poly_cells.points.size(); ++c) {
      const long long id = cell_count_ + static_cast<long long>(c) + 1;
      const std::vector<long long>& cell = poly_cells.points[c];
      check_points(cell, id, poly_cells.lines[c]);
      if (cell.size() != 3 && cell.size() != 4)
        throw InputError(file_, poly_cells.lines[c],
                         "cell " + std::to_string(id) + ": " + std::to_string(cell.size()) +
                             " points do not make a triangle or quad (3 or 4 points)");
      ShellElement shell;
      for (std::size_t a = 0; a < cell.size(); ++a)
        shell.nodes[a] = first_point + static_cast<int>(cell[a]);
      targets[verts + lines + c].shells.push_back(static_cast<int>(out_.mesh.shells.size()));
      out_.mesh.shells.push_back(shell);
      out_.shells.push_back({id, poly_cells.lines[c]});
    }
    cell_count_ += polys;

    read_attributes(piece.child("PointData"), point_count, first_point, nullptr);
    read_attributes(piece.child("CellData"), verts + lines + polys, first_cell, &targets);
  }

  struct CellTargets {
    std::vector<int> shells;
    std::vector<int> springs;
  };

  /// Keeps the one-component numeric arrays of <PointData> (targets == nullptr) or
  /// <CellData>, with the piece's first point / cell index.
  void read_attributes(const pugi::xml_node& data, long long count, long long first,
                       const std::vector<CellTargets>* targets) {
    if (!data) return;
    for (pugi::xml_node element = data.child("DataArray"); element;
         element = element.next_sibling("DataArray")) {
      const std::string type = element.attribute("type").value();
      const std::string components = element.attribute("NumberOfComponents").value();
      if (vtk_type_size(type) == 0 || (!components.empty() && components != "1")) continue;
      const ArrayValues array = read_array(element);
      expect_size(array, count,
                  std::string(targets ? "cell" : "point") + " data array '" + array.name + "'");
      if (!targets) {
        for (long long i = 0; i < count; ++i)
          if (array.values[i] != 0.0)
            point_labels_[array.name].push_back({array.values[i], static_cast<int>(first + i)});
        continue;
      }
      bool integral = is_vtk_integer_type(type);
      if (!integral) {
        integral = true;
        for (double v : array.values)
          integral = integral && v == std::round(v) && std::abs(v) < 1e15;
      }
      if (!integral) continue;
      // "set:N" is a membership flag: its non-zero cells form set N itself.
      const bool flag = array.name.rfind("set:", 0) == 0 && array.name.size() > 4;
      for (long long c = 0; c < count; ++c) {
        const long long value = std::llround(array.values[c]);
        if (value == 0) continue;
        const std::string set =
            flag ? array.name.substr(4) : array.name + "=" + std::to_string(value);
        for (int e : (*targets)[c].shells) out_.mesh.shell_sets[set].push_back(e);
        for (int s : (*targets)[c].springs) out_.mesh.spring_sets[set].push_back(s);
      }
    }
  }

  void build_sets() {
    for (auto& [name, labels] : point_labels_) {
      std::stable_sort(labels.begin(), labels.end(),
                       [](const auto& a, const auto& b) { return a.first < b.first; });
      std::vector<int>& members = out_.mesh.node_sets[name];
      for (const auto& [value, point] : labels) members.push_back(point);
    }
  }

  const XmlDocument& xml_;
  std::string file_;
  Appended appended_;
  VtkBinaryLayout layout_;
  MeshSource out_;
  long long cell_count_ = 0;
  std::map<std::string, std::vector<std::pair<double, int>>> point_labels_;
};

}  // namespace

MeshSource parse_vtp(std::string text, const std::filesystem::path& file) {
  Appended appended = cut_appended_data(&text);
  const XmlDocument xml(std::move(text), file.string());
  VtpParser parser(xml, std::move(appended));
  return parser.read();
}

MeshSource read_vtp(const std::filesystem::path& file) {
  return parse_vtp(read_file_text(file.string()), file);
}

}  // namespace valveplan::fem
