// xml_lite.h — the small subset of XML that VTK's .vtu files use.
//
// Elements with attributes and text, comments, the <?xml?> declaration, a <!DOCTYPE> (skipped,
// with its internal subset: dolfinx's XDMF files start with one). Not supported (neither VTK
// nor the XDMF writers write them): CDATA, entities other than the five predefined ones,
// namespaces (a prefixed name such as `xi:include` is kept whole).
// Why not a general XML library (libxml2, tinyxml2): VTK's raw appended data is not XML, and
// the parser must stop at it; the subset VTK and XDMF files use stays small.
// VTK puts raw binary data after `<AppendedData encoding="raw"> _`; that cannot be parsed as
// XML, so parsing stops there and `appended_offset` points at the byte after the '_'.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tl {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;
  std::vector<std::unique_ptr<XmlElement>> children;
  std::string_view text;  // the raw text content (between the tags), not unescaped
  int line = 0;

  const std::string* attribute(std::string_view key) const;
  // All direct children with this name.
  std::vector<const XmlElement*> children_named(std::string_view child) const;
  const XmlElement* child(std::string_view child) const;
  // The attribute without the blanks around it, for numbers: FreeFEM writes
  // NumberOfCells=" 4944", which VTK reads as 4944. nullptr when absent.
  std::optional<std::string_view> number_attribute(std::string_view key) const;
};

struct XmlDocument {
  std::unique_ptr<XmlElement> root;
  std::optional<std::size_t> appended_offset;  // byte after '_' of <AppendedData>
  std::string appended_encoding;               // "raw" or "base64"
};

// Parses `bytes`; throws InputError naming `file` and the line on malformed XML.
XmlDocument parse_xml(const std::vector<char>& bytes, const std::string& file);

}  // namespace tl
