// Checks on SVG text shared by the view tests: a tag-balance checker and a substring counter.
#pragma once

#include <regex>
#include <string>
#include <vector>

namespace garst::test {

// Checks that every element is closed in order and that '&' only starts an entity. Returns ""
// when well-formed, else what is wrong. Enough for SVG without CDATA or DOCTYPE.
inline std::string xml_problem(const std::string& doc) {
  std::vector<std::string> open;
  std::size_t i = 0;
  const std::regex entity("^&(amp|lt|gt|quot|apos|#[0-9]+);");
  while (i < doc.size()) {
    if (doc[i] == '&') {
      if (!std::regex_search(doc.substr(i, 8), entity)) return "bare & at " + std::to_string(i);
      ++i;
      continue;
    }
    if (doc[i] != '<') {
      if (doc[i] == '>') return "bare > at " + std::to_string(i);
      ++i;
      continue;
    }
    if (doc.compare(i, 4, "<!--") == 0) {
      const auto end = doc.find("-->", i + 4);
      if (end == std::string::npos) return "unclosed comment";
      i = end + 3;
      continue;
    }
    const auto end = doc.find('>', i);
    if (end == std::string::npos) return "unclosed tag";
    const std::string tag = doc.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.front() == '?') continue;
    if (tag.find('<') != std::string::npos) return "'<' inside tag " + tag;
    if (tag.front() == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name) return "unexpected </" + name + ">";
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n")));
    }
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

inline int count(const std::string& haystack, const std::string& needle) {
  int n = 0;
  for (std::size_t at = haystack.find(needle); at != std::string::npos;
       at = haystack.find(needle, at + 1))
    ++n;
  return n;
}

}  // namespace garst::test
