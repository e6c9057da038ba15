#include "garst/util/xml.hpp"

#include "garst/util/error.hpp"

namespace garst {

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  // XML 1.0 allows no control characters (a JSON string may hold them) nor ill-formed UTF-8:
  // the one escaping rule of garst (util/error.hpp) first, then XML's markup.
  for (const char c : one_line(text)) {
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

}  // namespace garst
