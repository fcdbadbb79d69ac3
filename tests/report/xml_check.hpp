#pragma once
// A tiny XML well-formedness checker for the SVG tests: matched tags, quoted attributes, no
// duplicate attributes, escaped text (only the five predefined entities and numeric references),
// exactly one root element. Collects every element with its attributes.
#include <cctype>
#include <map>
#include <string>
#include <vector>

namespace iso::test {

struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::string text;  // direct text content (unescaped entities kept as written)
  int parent = -1;   // index in XmlCheck::elements, -1 for the root
};

struct XmlCheck {
  bool ok = false;
  std::string error;
  std::vector<XmlElement> elements;
  /// Elements named `name` whose parent is the element with attribute id = `group`.
  std::vector<const XmlElement*> in_group(const std::string& group, const std::string& name) const {
    std::vector<const XmlElement*> out;
    for (const auto& e : elements) {
      if (e.name != name || e.parent < 0) continue;
      const auto& p = elements[static_cast<std::size_t>(e.parent)];
      auto it = p.attributes.find("id");
      if (it != p.attributes.end() && it->second == group) out.push_back(&e);
    }
    return out;
  }
  int count(const std::string& name) const {
    int n = 0;
    for (const auto& e : elements) n += e.name == name ? 1 : 0;
    return n;
  }
};

inline XmlCheck check_xml(const std::string& s) {
  XmlCheck out;
  std::vector<std::pair<std::string, std::size_t>> stack;  // name, element index
  std::size_t i = 0;
  int roots = 0;
  auto fail = [&](const std::string& m) {
    out.ok = false;
    out.error = m + " at offset " + std::to_string(i);
    return out;
  };
  auto name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == ':' || c == '.'; };
  auto check_entities = [&](const std::string& t) {
    for (std::size_t k = 0; k < t.size(); ++k) {
      if (t[k] == '<') return false;
      if (t[k] != '&') continue;
      const std::size_t e = t.find(';', k);
      if (e == std::string::npos) return false;
      const std::string ent = t.substr(k + 1, e - k - 1);
      if (!(ent == "amp" || ent == "lt" || ent == "gt" || ent == "quot" || ent == "apos" || (!ent.empty() && ent[0] == '#')))
        return false;
    }
    return true;
  };
  while (i < s.size()) {
    if (s[i] != '<') {
      const std::size_t e = s.find('<', i);
      const std::string text = s.substr(i, e == std::string::npos ? std::string::npos : e - i);
      if (!check_entities(text)) return fail("bad character or entity in text");
      bool blank = true;
      for (char c : text) blank = blank && std::isspace(static_cast<unsigned char>(c));
      if (!blank) {
        if (stack.empty()) return fail("text outside the root element");
        out.elements[stack.back().second].text += text;
      }
      if (e == std::string::npos) break;
      i = e;
      continue;
    }
    if (s.compare(i, 5, "<?xml") == 0) {
      if (i != 0) return fail("XML declaration not at the start");
      const std::size_t e = s.find("?>", i);
      if (e == std::string::npos) return fail("unterminated declaration");
      i = e + 2;
      continue;
    }
    if (s.compare(i, 4, "<!--") == 0) {
      const std::size_t e = s.find("-->", i);
      if (e == std::string::npos) return fail("unterminated comment");
      i = e + 3;
      continue;
    }
    if (s.compare(i, 2, "</") == 0) {
      std::size_t k = i + 2;
      while (k < s.size() && name_char(s[k])) ++k;
      const std::string name = s.substr(i + 2, k - i - 2);
      while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= s.size() || s[k] != '>') return fail("bad end tag");
      if (stack.empty() || stack.back().first != name) return fail("mismatched end tag </" + name + ">");
      stack.pop_back();
      i = k + 1;
      continue;
    }
    // start tag
    std::size_t k = i + 1;
    while (k < s.size() && name_char(s[k])) ++k;
    XmlElement el;
    el.name = s.substr(i + 1, k - i - 1);
    if (el.name.empty()) return fail("empty element name");
    bool self_close = false;
    while (true) {
      while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= s.size()) return fail("unterminated start tag");
      if (s[k] == '>') {
        ++k;
        break;
      }
      if (s[k] == '/') {
        if (k + 1 >= s.size() || s[k + 1] != '>') return fail("bad self-closing tag");
        self_close = true;
        k += 2;
        break;
      }
      std::size_t a = k;
      while (k < s.size() && name_char(s[k])) ++k;
      const std::string attr = s.substr(a, k - a);
      if (attr.empty() || k >= s.size() || s[k] != '=') return fail("bad attribute in <" + el.name + ">");
      ++k;
      if (k >= s.size() || (s[k] != '"' && s[k] != '\'')) return fail("unquoted attribute " + attr);
      const char q = s[k];
      const std::size_t e = s.find(q, k + 1);
      if (e == std::string::npos) return fail("unterminated attribute " + attr);
      const std::string value = s.substr(k + 1, e - k - 1);
      if (!check_entities(value)) return fail("bad entity in attribute " + attr);
      if (el.attributes.count(attr) != 0) return fail("duplicate attribute " + attr);
      el.attributes[attr] = value;
      k = e + 1;
    }
    if (stack.empty()) {
      if (++roots > 1) return fail("more than one root element");
    } else {
      el.parent = static_cast<int>(stack.back().second);
    }
    out.elements.push_back(el);
    if (!self_close) stack.emplace_back(el.name, out.elements.size() - 1);
    i = k;
  }
  if (!stack.empty()) return fail("unclosed element <" + stack.back().first + ">");
  if (roots != 1) return fail("no root element");
  out.ok = true;
  return out;
}

}  // namespace iso::test
