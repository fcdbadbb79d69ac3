#pragma once
// Private: a small table renderer for the text report (plain aligned columns or a Markdown table).
#include <algorithm>
#include <string>
#include <vector>

namespace iso::report::detail {

struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  // UTF-8 aware width (counts code points, enough for the µ, σ and ° we print).
  static std::size_t width(const std::string& s) {
    std::size_t w = 0;
    for (unsigned char ch : s)
      if ((ch & 0xC0) != 0x80) ++w;
    return w;
  }

  static std::string escape_pipes(const std::string& s) {
    std::string out;
    for (char ch : s) {
      if (ch == '|') out += '\\';
      out += ch;
    }
    return out;
  }

  std::string render(bool markdown) const {
    const std::size_t nc = header.size();
    std::vector<std::size_t> w(nc, 0);
    for (std::size_t c = 0; c < nc; ++c) w[c] = width(header[c]);
    for (const auto& r : rows)
      for (std::size_t c = 0; c < nc && c < r.size(); ++c)
        w[c] = std::max(w[c], width(markdown ? escape_pipes(r[c]) : r[c]));
    auto cell = [&](const std::vector<std::string>& r, std::size_t c) {
      std::string s = c < r.size() ? r[c] : std::string();
      if (markdown) s = escape_pipes(s);
      const std::size_t pad = w[c] - std::min(w[c], width(s));
      // first column left aligned (labels), the others right aligned (numbers)
      return c == 0 ? s + std::string(pad, ' ') : std::string(pad, ' ') + s;
    };
    std::string out;
    auto line = [&](const std::vector<std::string>& r) {
      if (markdown) out += "| ";
      for (std::size_t c = 0; c < nc; ++c) {
        if (c > 0) out += markdown ? " | " : "  ";
        out += cell(r, c);
      }
      if (markdown) out += " |";
      // plain: no trailing blanks
      while (!markdown && !out.empty() && out.back() == ' ') out.pop_back();
      out += '\n';
    };
    line(header);
    if (markdown) {
      out += "|";
      for (std::size_t c = 0; c < nc; ++c) {
        const std::size_t d = std::max<std::size_t>(w[c], 3);
        out += c == 0 ? " " + std::string(d, '-') + " |" : " " + std::string(d - 1, '-') + ": |";
      }
      out += '\n';
    } else {
      std::size_t total = 0;
      for (std::size_t c = 0; c < nc; ++c) total += w[c] + (c > 0 ? 2 : 0);
      out += std::string(total, '-') + '\n';
    }
    for (const auto& r : rows) line(r);
    return out;
  }
};

}  // namespace iso::report::detail
