// XML documents with line numbers (see the header). The text is parsed in place, so every
// node name and value points into text_; a node's line is found from that pointer by a
// binary search in the table of line starts, taken before parsing.
#include "fem/io/xml_document.hpp"

#include <algorithm>
#include <fstream>
#include <pugixml.hpp>
#include <sstream>

#include "fem/core/check.hpp"

namespace valveplan::fem {

XmlDocument::XmlDocument(std::string text, std::string file)
    : text_(std::move(text)), file_(std::move(file)), document_(new pugi::xml_document) {
  line_starts_.push_back(0);
  for (std::size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  const pugi::xml_parse_result result = document_->load_buffer_inplace(
      text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result)
    throw InputError(
        file_, line_of_offset(static_cast<std::size_t>(std::max<std::ptrdiff_t>(result.offset, 0))),
        std::string("malformed XML: ") + result.description());
}

XmlDocument::~XmlDocument() = default;

int XmlDocument::line_of_offset(std::size_t offset) const {
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  return static_cast<int>(it - line_starts_.begin());
}

int XmlDocument::line_of(const pugi::xml_node& node) const {
  const std::ptrdiff_t offset = node.offset_debug();
  return offset < 0 ? 0 : line_of_offset(static_cast<std::size_t>(offset));
}

std::string_view XmlDocument::text_of(const pugi::xml_node& element, std::size_t* offset) const {
  for (pugi::xml_node child = element.first_child(); child; child = child.next_sibling()) {
    if (child.type() != pugi::node_pcdata && child.type() != pugi::node_cdata) continue;
    const char* value = child.value();
    if (offset) *offset = static_cast<std::size_t>(value - text_.data());
    return std::string_view(value);
  }
  if (offset) *offset = 0;
  return {};
}

std::vector<XmlWord> XmlDocument::words(const pugi::xml_node& element) const {
  std::vector<XmlWord> out;
  std::size_t offset = 0;
  const std::string_view text = text_of(element, &offset);
  if (text.empty()) return out;
  // Lines are counted inside the value: in-place parsing may have compacted CR LF pairs.
  int line = line_of_offset(offset);
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == ',') {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t' && text[i] != '\r' &&
           text[i] != '\n' && text[i] != ',')
      ++i;
    out.push_back({text.substr(start, i - start), line});
  }
  return out;
}

std::optional<std::string> xml_attribute(const pugi::xml_node& element, const char* name) {
  const pugi::xml_attribute attribute = element.attribute(name);
  if (!attribute) return std::nullopt;
  return std::string(attribute.value());
}

std::string read_file_text(const std::string& file) {
  std::ifstream input(file, std::ios::binary);
  if (!input) throw InputError(file, 0, "cannot open the mesh file for reading");
  std::ostringstream buffer;
  buffer << input.rdbuf();
  if (input.bad()) throw InputError(file, 0, "read error");
  return buffer.str();
}

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace valveplan::fem
