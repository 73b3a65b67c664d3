#include "sources/xml_lite.h"

#include <cstring>

#include "core/error.h"

namespace tl {

const std::string* XmlElement::attribute(std::string_view key) const {
  for (const auto& [k, v] : attributes)
    if (k == key) return &v;
  return nullptr;
}

std::vector<const XmlElement*> XmlElement::children_named(std::string_view child) const {
  std::vector<const XmlElement*> out;
  for (const auto& c : children)
    if (c->name == child) out.push_back(c.get());
  return out;
}

const XmlElement* XmlElement::child(std::string_view child) const {
  for (const auto& c : children)
    if (c->name == child) return c.get();
  return nullptr;
}

std::optional<std::string_view> XmlElement::number_attribute(std::string_view key) const {
  const std::string* value = attribute(key);
  if (!value) return std::nullopt;
  std::string_view v = *value;
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!v.empty() && blank(v.front())) v.remove_prefix(1);
  while (!v.empty() && blank(v.back())) v.remove_suffix(1);
  return v;
}

namespace {

class XmlParser {
 public:
  XmlParser(const std::vector<char>& bytes, const std::string& file) : b_(bytes), file_(file) {}

  XmlDocument parse() {
    XmlDocument doc;
    doc_ = &doc;
    skip_misc();
    if (at_end()) fail("the file is empty or has no XML element");
    doc.root = element(0);
    return doc;
  }

 private:
  const std::vector<char>& b_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  XmlDocument* doc_ = nullptr;
  static constexpr int kMaxDepth = 64;  // VTK files nest 5 deep; deeper input is malicious

  bool at_end() const { return pos_ >= b_.size(); }
  char peek() const { return at_end() ? '\0' : b_[pos_]; }
  bool starts_with(const char* s) const {
    const std::size_t n = std::strlen(s);
    return pos_ + n <= b_.size() && std::memcmp(b_.data() + pos_, s, n) == 0;
  }
  void advance(std::size_t n = 1) {
    for (std::size_t i = 0; i < n && pos_ < b_.size(); ++i, ++pos_)
      if (b_[pos_] == '\n') ++line_;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(file_, "line " + std::to_string(line_), "malformed XML: " + what,
                     "the file is truncated or not a VTK XML file; write it again");
  }
  void skip_space() {
    while (!at_end() && (peek() == ' ' || peek() == '\t' || peek() == '\r' || peek() == '\n'))
      advance();
  }
  void skip_until(const char* end) {
    while (!at_end() && !starts_with(end)) advance();
    if (at_end()) fail(std::string("missing '") + end + "'");
    advance(std::strlen(end));
  }
  // Whitespace, comments and <?...?> between elements.
  void skip_misc() {
    while (true) {
      skip_space();
      if (starts_with("<?"))
        skip_until("?>");
      else if (starts_with("<!--"))
        skip_until("-->");
      else if (starts_with("<!DOCTYPE"))
        skip_doctype();
      else
        return;
    }
  }
  // <!DOCTYPE Xdmf SYSTEM "Xdmf.dtd" [ ... ]>: the internal subset may hold '>' inside its
  // declarations, so the brackets are matched.
  void skip_doctype() {
    advance(std::strlen("<!DOCTYPE"));
    while (!at_end() && peek() != '>' && peek() != '[') advance();
    if (peek() == '[') skip_until("]");
    skip_until(">");
  }
  static bool name_char(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-' || c == '.' || c == ':';
  }
  std::string name() {
    const std::size_t start = pos_;
    while (!at_end() && name_char(peek())) advance();
    if (pos_ == start) fail("expected a name");
    return std::string(b_.data() + start, pos_ - start);
  }
  std::string unescape(std::string_view raw) {
    std::string out;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      if (raw[i] != '&') {
        out += raw[i];
        continue;
      }
      static const std::pair<const char*, char> entities[] = {
          {"&lt;", '<'}, {"&gt;", '>'}, {"&amp;", '&'}, {"&quot;", '"'}, {"&apos;", '\''}};
      bool found = false;
      for (const auto& [e, c] : entities) {
        if (raw.substr(i, std::strlen(e)) == e) {
          out += c;
          i += std::strlen(e) - 1;
          found = true;
          break;
        }
      }
      if (!found) fail("unknown entity in an attribute");
    }
    return out;
  }

  std::unique_ptr<XmlElement> element(int depth) {
    if (depth > kMaxDepth) fail("elements nested deeper than " + std::to_string(kMaxDepth));
    if (peek() != '<') fail("expected '<'");
    advance();
    auto e = std::make_unique<XmlElement>();
    e->line = line_;
    e->name = name();
    while (true) {
      skip_space();
      if (at_end()) fail("unterminated tag <" + e->name + ">");
      if (starts_with("/>")) {
        advance(2);
        return e;
      }
      if (peek() == '>') {
        advance();
        break;
      }
      std::string key = name();
      skip_space();
      if (peek() != '=') fail("expected '=' after attribute " + key);
      advance();
      skip_space();
      const char quote = peek();
      if (quote != '"' && quote != '\'') fail("expected a quoted value for attribute " + key);
      advance();
      const std::size_t start = pos_;
      while (!at_end() && peek() != quote) advance();
      if (at_end()) fail("unterminated value of attribute " + key);
      std::string value = unescape({b_.data() + start, pos_ - start});
      advance();
      e->attributes.emplace_back(std::move(key), std::move(value));
    }
    if (e->name == "AppendedData") {
      // Raw bytes follow the '_' marker: stop parsing the XML here.
      while (!at_end() && peek() != '_') advance();
      if (at_end()) fail("<AppendedData> has no '_' marker");
      doc_->appended_offset = pos_ + 1;
      const std::string* enc = e->attribute("encoding");
      doc_->appended_encoding = enc ? *enc : "raw";
      pos_ = b_.size();
      return e;
    }
    const std::size_t text_start = pos_;
    std::size_t text_end = pos_;
    while (true) {
      while (!at_end() && peek() != '<') advance();
      if (at_end()) fail("missing </" + e->name + ">");
      if (e->children.empty()) text_end = pos_;
      if (starts_with("<!--")) {
        skip_until("-->");
        continue;
      }
      if (starts_with("</")) {
        advance(2);
        const std::string closing = name();
        if (closing != e->name) fail("</" + closing + "> closes <" + e->name + ">");
        skip_space();
        if (peek() != '>') fail("expected '>'");
        advance();
        break;
      }
      e->children.push_back(element(depth + 1));
      if (doc_->appended_offset) return e;  // the document ended inside AppendedData
    }
    e->text = {b_.data() + text_start, text_end - text_start};
    return e;
  }
};

}  // namespace

XmlDocument parse_xml(const std::vector<char>& bytes, const std::string& file) {
  return XmlParser(bytes, file).parse();
}

}  // namespace tl
