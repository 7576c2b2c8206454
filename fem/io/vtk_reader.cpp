// Legacy VTK ASCII reader (see the header). The file is read as a TokenStream of
// whitespace-separated tokens that remember their line; sections are read in any order
// and turned into the mesh at the end, when the point and cell counts are known.
#include "fem/io/vtk_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include "fem/core/check.hpp"
#include "fem/io/text_parsing.hpp"
#include "fem/io/token_stream.hpp"

namespace valveplan::fem {
namespace {

/// A cell as written: its VTK type, point indices and line.
struct FileCell {
  int type = 0;
  int line = 0;
  std::vector<long long> points;
};

/// A one-component attribute array (other arrays are skipped while reading).
struct FileArray {
  std::string name;
  bool integer_type = false;
  int line = 0;
  std::vector<double> values;
};

bool is_integer_type(const std::string& type) {
  static const std::set<std::string> types = {
      "bit",           "char",         "unsigned_char", "short",         "unsigned_short",
      "int",           "unsigned_int", "long",          "unsigned_long", "vtkidtype",
      "vtktypeint8",   "vtktypeuint8", "vtktypeint16",  "vtktypeuint16", "vtktypeint32",
      "vtktypeuint32", "vtktypeint64", "vtktypeuint64"};
  return types.count(to_lower(type)) > 0;
}

bool is_real_type(const std::string& type) {
  const std::string lower = to_lower(type);
  return lower == "float" || lower == "double" || lower == "vtktypefloat32" ||
         lower == "vtktypefloat64";
}

std::string upper(const Token& token) { return to_upper(token.text); }

class VtkParser {
 public:
  VtkParser(TokenStream& tokens, bool polydata) : tokens_(tokens), polydata_(polydata) {}

  void read() {
    while (const std::optional<Token> token = tokens_.peek()) {
      const std::string keyword = upper(*token);
      tokens_.next(keyword);
      if (keyword == "POINTS") {
        read_points();
      } else if (polydata_ &&
                 (keyword == "VERTICES" || keyword == "LINES" || keyword == "POLYGONS")) {
        const int type = keyword == "VERTICES" ? 2 : keyword == "LINES" ? 4 : 7;
        read_cells(keyword, type,
                   keyword == "VERTICES" ? vertices_
                   : keyword == "LINES"  ? lines_
                                         : polygons_);
      } else if (polydata_ && keyword == "TRIANGLE_STRIPS") {
        throw InputError(tokens_.file(), token->line,
                         "TRIANGLE_STRIPS are not supported: triangulate the surface");
      } else if (!polydata_ && keyword == "CELLS") {
        read_cells("CELLS", 0, grid_cells_);
      } else if (!polydata_ && keyword == "CELL_TYPES") {
        read_cell_types(*token);
      } else if (keyword == "POINT_DATA" || keyword == "CELL_DATA") {
        const bool point = keyword == "POINT_DATA";
        const long long count = tokens_.next_integer(keyword + " count");
        (point ? point_data_count_ : cell_data_count_) = count;
        (point ? point_data_line_ : cell_data_line_) = token->line;
        read_attributes(count, point ? point_arrays_ : cell_arrays_);
      } else if (keyword == "FIELD") {
        read_field(nullptr);
      } else if (keyword == "METADATA") {
        tokens_.skip_to_blank_line();
      } else {
        throw InputError(tokens_.file(), token->line,
                         "unexpected '" + std::string(token->text) + "' in the " +
                             (polydata_ ? "POLYDATA" : "UNSTRUCTURED_GRID") + " dataset");
      }
    }
  }

  MeshSource build(const std::filesystem::path& file) const;

 private:
  void read_points() {
    const long long count = tokens_.next_integer("POINTS count");
    tokens_.next("POINTS data type");
    if (count < 0) throw InputError(tokens_.file(), tokens_.line(), "negative POINTS count");
    // Grow as values arrive: a corrupt count ends in "unexpected end of file", not in a
    // huge allocation.
    points_.clear();
    point_lines_.clear();
    for (long long i = 0; i < count; ++i) {
      Vec3 point;
      for (int d = 0; d < 3; ++d) {
        const Token token = tokens_.next("POINTS coordinates");
        if (d == 0) point_lines_.push_back(token.line);
        point[d] = parse_real(token.text, tokens_.file(), token.line, "point coordinate");
      }
      points_.push_back(point);
    }
  }

  /// Reads a cell section in the legacy "n size" layout or the OFFSETS/CONNECTIVITY one.
  void read_cells(const std::string& keyword, int type, std::vector<FileCell>& cells) {
    const long long count = tokens_.next_integer(keyword + " count");
    const long long size = tokens_.next_integer(keyword + " size");
    const std::optional<Token> following = tokens_.peek();
    if (following && upper(*following) == "OFFSETS") {
      tokens_.next("OFFSETS");
      tokens_.next("OFFSETS data type");
      std::vector<long long> offsets;
      for (long long k = 0; k < count; ++k)
        offsets.push_back(tokens_.next_integer(keyword + " offset"));
      const Token header = tokens_.next("CONNECTIVITY");
      if (upper(header) != "CONNECTIVITY")
        throw InputError(tokens_.file(), header.line, "expected CONNECTIVITY after OFFSETS");
      tokens_.next("CONNECTIVITY data type");
      for (size_t c = 0; c + 1 < offsets.size(); ++c) {
        const long long point_count = offsets[c + 1] - offsets[c];
        if (point_count < 0)
          throw InputError(tokens_.file(), header.line, keyword + " offsets decrease");
        cells.push_back(read_cell_points(type, point_count, keyword));
      }
      if (!offsets.empty() && offsets.back() != size)
        throw InputError(tokens_.file(), header.line,
                         keyword + ": last offset differs from the connectivity size");
      return;
    }
    long long read = 0;
    for (long long c = 0; c < count; ++c) {
      const Token first = tokens_.next(keyword + " point count");
      const long long point_count =
          parse_integer(first.text, tokens_.file(), first.line, keyword + " point count");
      if (point_count < 0) throw InputError(tokens_.file(), first.line, "negative point count");
      FileCell cell = read_cell_points(type, point_count, keyword);
      cell.line = first.line;
      cells.push_back(std::move(cell));
      read += point_count + 1;
    }
    if (read != size)
      throw InputError(tokens_.file(), tokens_.line(),
                       keyword + " size " + std::to_string(size) + " does not match the " +
                           std::to_string(read) + " numbers listed");
  }

  FileCell read_cell_points(int type, long long point_count, const std::string& keyword) {
    FileCell cell;
    cell.type = type;
    for (long long k = 0; k < point_count; ++k) {
      const Token token = tokens_.next(keyword + " point index");
      if (k == 0) cell.line = token.line;
      cell.points.push_back(parse_integer(token.text, tokens_.file(), token.line, "point index"));
    }
    return cell;
  }

  void read_cell_types(const Token& keyword) {
    const long long count = tokens_.next_integer("CELL_TYPES count");
    if (count != static_cast<long long>(grid_cells_.size()))
      throw InputError(tokens_.file(), keyword.line,
                       "CELL_TYPES count " + std::to_string(count) + " differs from the " +
                           std::to_string(grid_cells_.size()) + " CELLS read before it");
    for (FileCell& cell : grid_cells_) {
      const Token token = tokens_.next("CELL_TYPES");
      cell.type =
          static_cast<int>(parse_integer(token.text, tokens_.file(), token.line, "cell type"));
      type_lines_.push_back(token.line);
    }
  }

  /// Reads attribute arrays until the next section; keeps one-component numeric arrays.
  void read_attributes(long long count, std::vector<FileArray>& arrays) {
    static const std::set<std::string> attribute_keywords = {
        "SCALARS", "COLOR_SCALARS",       "LOOKUP_TABLE", "VECTORS",
        "NORMALS", "TEXTURE_COORDINATES", "TENSORS",      "TENSORS6",
        "FIELD",   "GLOBAL_IDS",          "PEDIGREE_IDS", "METADATA"};
    while (const std::optional<Token> token = tokens_.peek()) {
      const std::string keyword = upper(*token);
      if (!attribute_keywords.count(keyword)) return;
      tokens_.next(keyword);
      if (keyword == "SCALARS") {
        FileArray array;
        array.line = token->line;
        array.name = std::string(tokens_.next("SCALARS name").text);
        const std::string type(tokens_.next("SCALARS data type").text);
        long long components = 1;
        const std::optional<Token> maybe = tokens_.peek();
        if (maybe && maybe->line == token->line && is_integer(maybe->text))
          components = tokens_.next_integer("SCALARS component count");
        const std::optional<Token> table = tokens_.peek();
        if (table && upper(*table) == "LOOKUP_TABLE") {
          tokens_.next("LOOKUP_TABLE");
          tokens_.next("LOOKUP_TABLE name");
        }
        read_values(std::move(array), type, count * components,
                    components == 1 ? &arrays : nullptr);
      } else if (keyword == "FIELD") {
        read_field(&arrays, count);
      } else if (keyword == "METADATA") {
        tokens_.skip_to_blank_line();
      } else {
        skip_attribute(keyword, count);
      }
    }
  }

  void skip_attribute(const std::string& keyword, long long count) {
    long long values = 0;
    tokens_.next(keyword + " name");
    if (keyword == "COLOR_SCALARS") {
      values = count * tokens_.next_integer("COLOR_SCALARS component count");
    } else if (keyword == "LOOKUP_TABLE") {
      values = 4 * tokens_.next_integer("LOOKUP_TABLE size");
    } else if (keyword == "TEXTURE_COORDINATES") {
      values = count * tokens_.next_integer("TEXTURE_COORDINATES dimension");
      tokens_.next("data type");
    } else {
      tokens_.next("data type");
      const long long per_item = keyword == "TENSORS"                           ? 9
                                 : keyword == "TENSORS6"                        ? 6
                                 : keyword == "VECTORS" || keyword == "NORMALS" ? 3
                                                                                : 1;
      values = count * per_item;
    }
    for (long long k = 0; k < values; ++k) tokens_.next(keyword + " values");
  }

  /// FIELD name n, then n arrays "name components tuples type" + values. Keeps the
  /// one-component arrays of `expected_tuples` tuples in *arrays when non-null.
  void read_field(std::vector<FileArray>* arrays, long long expected_tuples = -1) {
    tokens_.next("FIELD name");
    const long long array_count = tokens_.next_integer("FIELD array count");
    for (long long a = 0; a < array_count; ++a) {
      const Token name = tokens_.next("FIELD array name");
      if (upper(name) == "NULL_ARRAY") continue;
      const long long components = tokens_.next_integer("FIELD array component count");
      const long long tuples = tokens_.next_integer("FIELD array tuple count");
      const std::string type(tokens_.next("FIELD array data type").text);
      if (arrays && components == 1 && tuples != expected_tuples)
        throw InputError(tokens_.file(), name.line,
                         "array '" + std::string(name.text) + "' has " + std::to_string(tuples) +
                             " values, expected " + std::to_string(expected_tuples));
      FileArray array;
      array.name = std::string(name.text);
      array.line = name.line;
      read_values(std::move(array), type, components * tuples, components == 1 ? arrays : nullptr);
      const std::optional<Token> maybe = tokens_.peek();
      if (maybe && upper(*maybe) == "METADATA") {
        tokens_.next("METADATA");
        tokens_.skip_to_blank_line();
      }
    }
  }

  /// Reads `count` values; appends the array to *arrays when non-null and numeric.
  void read_values(FileArray array, const std::string& type, long long count,
                   std::vector<FileArray>* arrays) {
    const bool keep = arrays && (is_integer_type(type) || is_real_type(type));
    array.integer_type = is_integer_type(type);
    for (long long k = 0; k < count; ++k) {
      const Token token = tokens_.next("values of array '" + array.name + "'");
      if (keep)
        array.values.push_back(parse_real(token.text, tokens_.file(), token.line,
                                          "value of array '" + array.name + "'"));
    }
    if (keep) arrays->push_back(std::move(array));
  }

  TokenStream& tokens_;
  bool polydata_;
  std::vector<Vec3> points_;
  std::vector<int> point_lines_;
  std::vector<FileCell> vertices_, lines_, polygons_, grid_cells_;
  std::vector<int> type_lines_;
  long long point_data_count_ = -1, cell_data_count_ = -1;
  int point_data_line_ = 0, cell_data_line_ = 0;
  std::vector<FileArray> point_arrays_, cell_arrays_;
};

std::string cell_type_name(int type) {
  static const std::map<int, std::string> names = {{6, "triangle strip"},
                                                   {8, "pixel"},
                                                   {10, "tetra"},
                                                   {11, "voxel"},
                                                   {12, "hexahedron"},
                                                   {13, "wedge"},
                                                   {14, "pyramid"},
                                                   {21, "quadratic edge"},
                                                   {22, "quadratic triangle"},
                                                   {23, "quadratic quad"},
                                                   {24, "quadratic tetra"},
                                                   {25, "quadratic hexahedron"}};
  const auto it = names.find(type);
  return it == names.end() ? "unknown" : it->second;
}

/// Where one file cell went in the mesh: shells and/or springs.
struct CellTargets {
  std::vector<int> shells;
  std::vector<int> springs;
};

MeshSource VtkParser::build(const std::filesystem::path& file) const {
  const std::string name = file.string();
  MeshSource out;
  out.file = file;
  out.element_word = "cell";
  Mesh& mesh = out.mesh;
  mesh.nodes = points_;
  for (size_t i = 0; i < points_.size(); ++i)
    out.nodes.push_back({static_cast<long long>(i) + 1, point_lines_[i]});

  std::vector<FileCell> cells;  // in VTK cell order
  if (polydata_) {
    for (const auto* section : {&vertices_, &lines_, &polygons_})
      cells.insert(cells.end(), section->begin(), section->end());
  } else {
    cells = grid_cells_;
    if (!cells.empty() && type_lines_.empty())
      throw InputError(name, cells.front().line, "CELLS without CELL_TYPES");
  }

  const long long point_count = static_cast<long long>(points_.size());
  std::vector<CellTargets> targets(cells.size());
  for (size_t c = 0; c < cells.size(); ++c) {
    const FileCell& cell = cells[c];
    const long long id = static_cast<long long>(c) + 1;
    const std::string label = "cell " + std::to_string(id);
    for (long long p : cell.points)
      if (p < 0 || p >= point_count)
        throw InputError(name, cell.line,
                         label + " references point " + std::to_string(p) +
                             ", which is not defined (points are 0.." +
                             std::to_string(point_count - 1) + ")");
    const int type_line = polydata_ ? cell.line : type_lines_[c];
    const size_t n = cell.points.size();
    const bool shell = cell.type == 5 || cell.type == 9 || cell.type == 7;
    const bool line = cell.type == 3 || cell.type == 4;
    if (cell.type == 1 || cell.type == 2) continue;
    if (!shell && !line)
      throw InputError(name, type_line,
                       label + ": unknown element type (VTK cell type " +
                           std::to_string(cell.type) + ", " + cell_type_name(cell.type) +
                           "); supported: 5 triangle, 9 quad, 7 polygon of 3-4 points, 3 line, "
                           "4 polyline");
    const bool size_ok = cell.type == 5   ? n == 3
                         : cell.type == 9 ? n == 4
                         : cell.type == 7 ? (n == 3 || n == 4)
                         : cell.type == 3 ? n == 2
                                          : n >= 2;
    if (!size_ok)
      throw InputError(name, cell.line,
                       label + ": " + std::to_string(n) + " points do not make a " +
                           (shell ? "triangle or quad (3 or 4 points)" : "line (2 points)"));
    if (shell) {
      ShellElement element;
      for (size_t a = 0; a < n; ++a) element.nodes[a] = static_cast<int>(cell.points[a]);
      targets[c].shells.push_back(static_cast<int>(mesh.shells.size()));
      mesh.shells.push_back(element);
      out.shells.push_back({id, cell.line});
    } else {
      for (size_t a = 0; a + 1 < n; ++a) {
        targets[c].springs.push_back(static_cast<int>(mesh.springs.size()));
        mesh.springs.push_back(
            {static_cast<int>(cell.points[a]), static_cast<int>(cell.points[a + 1])});
        out.springs.push_back({id, cell.line});
      }
    }
  }

  if (point_data_count_ >= 0 && point_data_count_ != point_count)
    throw InputError(name, point_data_line_,
                     "POINT_DATA " + std::to_string(point_data_count_) + " differs from the " +
                         std::to_string(point_count) + " points");
  if (cell_data_count_ >= 0 && cell_data_count_ != static_cast<long long>(cells.size()))
    throw InputError(name, cell_data_line_,
                     "CELL_DATA " + std::to_string(cell_data_count_) + " differs from the " +
                         std::to_string(cells.size()) + " cells");

  for (const FileArray& array : point_arrays_) {
    std::vector<int> members;
    for (size_t i = 0; i < array.values.size(); ++i)
      if (array.values[i] != 0.0) members.push_back(static_cast<int>(i));
    // Ordered by value (ties in point order): 1, 2, 3, ... along a loop keep its order.
    std::stable_sort(members.begin(), members.end(),
                     [&](int a, int b) { return array.values[a] < array.values[b]; });
    if (!members.empty()) mesh.node_sets[array.name] = std::move(members);
  }

  for (const FileArray& array : cell_arrays_) {
    bool whole = true;
    for (double v : array.values) whole = whole && v == std::round(v) && std::abs(v) < 1e15;
    if (!array.integer_type && !whole) continue;
    // "set:N" is a membership flag: its non-zero cells form set N itself.
    const bool flag = array.name.rfind("set:", 0) == 0 && array.name.size() > 4;
    for (size_t c = 0; c < array.values.size(); ++c) {
      const long long value = static_cast<long long>(std::llround(array.values[c]));
      if (value == 0) continue;
      const std::string set =
          flag ? array.name.substr(4) : array.name + "=" + std::to_string(value);
      for (int e : targets[c].shells) mesh.shell_sets[set].push_back(e);
      for (int s : targets[c].springs) mesh.spring_sets[set].push_back(s);
    }
  }
  return out;
}

}  // namespace

MeshSource parse_vtk(std::istream& input, const std::filesystem::path& file) {
  const std::string name = file.string();
  std::vector<std::string> lines;
  for (std::string line; std::getline(input, line);) lines.push_back(std::move(line));
  if (input.bad()) throw InputError(name, static_cast<int>(lines.size()), "read error");
  if (lines.empty() || to_lower(trim(lines[0])).rfind("# vtk datafile version", 0) != 0)
    throw InputError(name, 1, "not a legacy VTK file (expected '# vtk DataFile Version x.x')");
  if (lines.size() < 4)
    throw InputError(name, static_cast<int>(lines.size()), "truncated VTK header");
  const std::string format = to_upper(trim(lines[2]));
  if (format == "BINARY")
    throw InputError(name, 3, "binary VTK files are not supported: save as ASCII");
  if (format != "ASCII") throw InputError(name, 3, "expected ASCII or BINARY");

  TokenStream tokens(lines, 3, name);
  const Token dataset = tokens.next("DATASET");
  if (upper(dataset) != "DATASET")
    throw InputError(name, dataset.line,
                     "expected 'DATASET POLYDATA' or 'DATASET UNSTRUCTURED_GRID'");
  const Token kind = tokens.next("DATASET type");
  const std::string type = upper(kind);
  if (type != "POLYDATA" && type != "UNSTRUCTURED_GRID")
    throw InputError(name, kind.line,
                     "unsupported dataset '" + std::string(kind.text) +
                         "' (supported: POLYDATA, UNSTRUCTURED_GRID)");
  VtkParser parser(tokens, type == "POLYDATA");
  parser.read();
  return parser.build(file);
}

MeshSource read_vtk(const std::filesystem::path& file) {
  std::ifstream input(file);
  if (!input) throw InputError(file.string(), 0, "cannot open the mesh file for reading");
  return parse_vtk(input, file);
}

}  // namespace valveplan::fem
