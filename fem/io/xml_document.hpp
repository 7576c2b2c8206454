// An XML file parsed for the mesh readers of XML formats (VTK XML PolyData, FEBio): the
// pugixml tree plus a table of line starts, so that every message can name the line of an
// element or a number inside an element's text. Parse errors are InputErrors naming the
// file and line. pugixml is a private dependency of fem: only fem/io/*.cpp include it.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace pugi {
class xml_document;
class xml_node;
}  // namespace pugi

namespace valveplan::fem {

/// One whitespace- or comma-separated word of an element's text, with its line.
struct XmlWord {
  std::string_view text;
  int line = 0;  ///< 1-based
};

/// A parsed XML document that remembers where each node came from.
class XmlDocument {
 public:
  /// Parses `text` (kept in the object). `file` names the source in messages. Throws
  /// InputError(file, line, "malformed XML: <reason>") when the text is not well-formed.
  XmlDocument(std::string text, std::string file);
  ~XmlDocument();
  XmlDocument(const XmlDocument&) = delete;
  XmlDocument& operator=(const XmlDocument&) = delete;

  const pugi::xml_document& document() const { return *document_; }
  const std::string& file() const { return file_; }

  /// 1-based line of an element (its '<'); 0 when unknown.
  int line_of(const pugi::xml_node& node) const;
  /// 1-based line of byte `offset` of the text.
  int line_of_offset(std::size_t offset) const;
  /// The element's text (its first character-data child) split at blanks and commas, each
  /// word with its line. Empty for an element without text.
  std::vector<XmlWord> words(const pugi::xml_node& element) const;
  /// The element's text as one string_view into the document (empty when none) and the
  /// byte offset where it starts.
  std::string_view text_of(const pugi::xml_node& element, std::size_t* offset = nullptr) const;

 private:
  std::string text_;
  std::string file_;
  std::unique_ptr<pugi::xml_document> document_;
  std::vector<std::size_t> line_starts_;
};

/// The value of attribute `name` of `element`, or nullopt when absent.
std::optional<std::string> xml_attribute(const pugi::xml_node& element, const char* name);

/// Reads a whole file into a string. Throws InputError(file, 0, "cannot open ...").
std::string read_file_text(const std::string& file);

/// Escapes &, <, >, " and ' for use in XML text and attribute values (the writers of XML
/// formats: FEBio, XDMF).
std::string xml_escape(const std::string& text);

}  // namespace valveplan::fem
