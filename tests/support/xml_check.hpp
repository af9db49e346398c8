#pragma once
// A small well-formedness check for the XML (SVG) the library writes, independent of the writer:
// every tag closes in order, attribute values are quoted, and no attribute appears twice in one
// tag (a duplicate makes strict parsers such as browsers' and librsvg's reject the whole file).
#include <set>
#include <string>
#include <vector>

namespace wrench_balancing::testing {

/// "" when `doc` is well-formed in the sense above, else what is wrong and where.
inline std::string xml_problem(const std::string& doc) {
  std::vector<std::string> open;
  std::size_t i = 0;
  const auto at = [&](std::size_t pos) { return " at offset " + std::to_string(pos); };
  while ((i = doc.find('<', i)) != std::string::npos) {
    if (doc.compare(i, 4, "<!--") == 0) {
      const std::size_t e = doc.find("-->", i);
      if (e == std::string::npos) return "unterminated comment" + at(i);
      i = e + 3;
      continue;
    }
    const std::size_t end = doc.find('>', i);
    if (end == std::string::npos) return "unterminated tag" + at(i);
    if (doc[i + 1] == '?') {  // <?xml ...?>
      i = end + 1;
      continue;
    }
    if (doc[i + 1] == '/') {
      const std::string name = doc.substr(i + 2, end - i - 2);
      if (open.empty() || open.back() != name) {
        return "</" + name + "> closes " + (open.empty() ? "nothing" : "<" + open.back() + ">") +
               at(i);
      }
      open.pop_back();
      i = end + 1;
      continue;
    }
    std::size_t p = i + 1;
    while (p < end && doc[p] != ' ' && doc[p] != '/' && doc[p] != '\n') ++p;
    const std::string name = doc.substr(i + 1, p - i - 1);
    std::set<std::string> attributes;
    std::size_t tag_end = end;
    while (p < tag_end) {
      while (p < tag_end && (doc[p] == ' ' || doc[p] == '\n')) ++p;
      if (p >= tag_end || doc[p] == '/') break;
      const std::size_t eq = doc.find('=', p);
      if (eq == std::string::npos || eq > tag_end)
        return "attribute without value in <" + name + ">" + at(p);
      const std::string attribute = doc.substr(p, eq - p);
      if (!attributes.insert(attribute).second) {
        return "attribute '" + attribute + "' repeated in <" + name + ">" + at(i);
      }
      if (doc[eq + 1] != '"') return "unquoted attribute '" + attribute + "'" + at(eq);
      const std::size_t close = doc.find('"', eq + 2);
      if (close == std::string::npos) return "unterminated attribute value" + at(eq);
      p = close + 1;
      if (close >= tag_end) tag_end = doc.find('>', close);  // a '>' inside a value
    }
    if (doc[tag_end - 1] != '/') open.push_back(name);
    i = tag_end + 1;
  }
  if (!open.empty()) return "<" + open.back() + "> is never closed";
  return "";
}

}  // namespace wrench_balancing::testing
