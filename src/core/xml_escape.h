// xml_escape.h — text for XML attributes and content (the .vtu writer, the SVG figure): the
// five characters XML reserves become entities ("a<b" → "a&lt;b").
#pragma once

#include <string>

namespace tl {

inline std::string xml_escaped(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace tl
