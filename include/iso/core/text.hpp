#pragma once
/// \file
/// Locale-independent text primitives shared by every reader and writer of iso (io, planning,
/// geodesy, the programs): number parsing that consumes the whole field, shortest round-trip
/// number formatting, whitespace fields with 1-based columns, a token stream and a line cursor
/// with 1-based line/column, trimming, ASCII case-insensitive comparison, whole-file reading and
/// writing.
///
/// Conventions
/// - Nothing here depends on the C/C++ locale: numbers go through std::from_chars/std::to_chars,
///   character classes are ASCII. An application that calls `std::setlocale(LC_ALL, "de_DE.UTF-8")`
///   still reads "1.5" as 1.5 and rejects "1,5" (the C library's conversions would read "1,5" there).
/// - Whitespace is ' ', '\t', '\n', '\r', '\v', '\f'. Lines end at "\n" or "\r\n"; a last line
///   without a line end counts. Lines, columns and field numbers are 1-based; a column counts bytes.
/// - Number grammar: `[+|-] digits [. digits] [(e|E) [+|-] digits]` (also ".5" and "5."), the whole
///   text, no surrounding blanks (trim first where blanks are allowed). NaN and infinity are
///   rejected, as are values beyond the range of double (overflow |x| > 1.8e308, and underflow
///   0 < |x| < 4.9e-324 which would silently read as 0). Hexadecimal is not accepted.
/// - Failures are `Status::parse_error` (malformed text) or `Status::out_of_domain` (a well-formed
///   number outside the range asked for) whose message says what is wrong, e.g.
///   "not a number (unexpected ',5' after '1')"; readers add file, line, column, field and value
///   (`core::InputError`).
/// - Nothing allocates on success except the functions returning std::string or std::vector.
/// - `format(fmt, ...)` is printf with the "C" locale's decimal point whatever `setlocale` says
///   (reports, exports and messages must not turn 1.5 into "1,5" inside a host application).
/// - Error messages write numbers with `to_text(v)` (shortest round trip for floating values),
///   never `std::to_string(double)`, which is "%f": it prints 1e-05 as "0.000010", 2e-7 as
///   "0.000000", and follows the C locale.
///
/// Example:
/// \code
///   iso::core::Tokens tokens(text);
///   std::string_view tok;
///   while (tokens.next(&tok)) {
///     auto v = iso::core::parse_double(tok);
///     if (!v) return iso::core::input_error("a.txt", tokens.line(), tokens.column(), "x", std::string(tok),
///                                           v.status().message()).to_status();
///     sum += *v;
///   }
/// \endcode

#include <charconv>
#include <clocale>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

#include "iso/core/status.hpp"

namespace iso::core {

// ---------------------------------------------------------------------------------------------
// Characters and strings

/// ASCII whitespace: ' ', '\t', '\n', '\r', '\v', '\f' (unlike std::isspace, locale independent).
constexpr bool is_space(char c) noexcept {
  constexpr std::uint64_t kMask = (1ULL << ' ') | (1ULL << '\t') | (1ULL << '\n') | (1ULL << '\r') | (1ULL << '\v') |
                                  (1ULL << '\f');
  const auto u = static_cast<unsigned char>(c);
  return u <= ' ' && ((kMask >> u) & 1U) != 0;
}

/// ASCII lower case ('A'..'Z' -> 'a'..'z', every other byte unchanged).
constexpr char ascii_lower(char c) noexcept { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

/// `s` without leading and trailing whitespace.
constexpr std::string_view trim(std::string_view s) noexcept {
  std::size_t b = 0, e = s.size();
  while (b < e && is_space(s[b])) ++b;
  while (e > b && is_space(s[e - 1])) --e;
  return s.substr(b, e - b);
}

/// ASCII case-insensitive equality.
constexpr bool iequals(std::string_view a, std::string_view b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (ascii_lower(a[i]) != ascii_lower(b[i])) return false;
  return true;
}

/// ASCII case-insensitive prefix test.
constexpr bool istarts_with(std::string_view s, std::string_view prefix) noexcept {
  return s.size() >= prefix.size() && iequals(s.substr(0, prefix.size()), prefix);
}

/// `s` in ASCII lower case.
inline std::string to_lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = ascii_lower(c);
  return r;
}

// ---------------------------------------------------------------------------------------------
// Numbers

namespace text_detail {
constexpr bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

// Drops one leading '+' not followed by another sign (std::from_chars accepts no '+').
constexpr std::string_view drop_plus(std::string_view t) noexcept {
  if (t.size() > 1 && t[0] == '+' && t[1] != '+' && t[1] != '-') t.remove_prefix(1);
  return t;
}

// Decimal exponent of the first significant digit of a number that from_chars found out of range
// (error path only): < 0 means underflow, else overflow.
inline long long decimal_magnitude(std::string_view t) {
  std::size_t i = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  long long mag = 0;
  bool seen = false, point = false;
  for (; i < t.size(); ++i) {
    const char c = t[i];
    if (c == '.') {
      point = true;
    } else if (is_digit(c)) {
      if (!seen && c != '0') {
        seen = true;
        if (point) --mag;  // the first significant digit after the point: 10^(mag)
      } else if (seen && !point) {
        ++mag;
      } else if (!seen && point) {
        --mag;
      }
    } else {
      break;
    }
  }
  if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
    std::string_view e = t.substr(i + 1);
    if (!e.empty() && e[0] == '+') e.remove_prefix(1);
    long long x = 0;
    const auto r = std::from_chars(e.data(), e.data() + e.size(), x);
    if (r.ec == std::errc::result_out_of_range) x = (!e.empty() && e[0] == '-') ? -(1LL << 40) : (1LL << 40);
    mag += x;
  }
  return mag;
}

inline Status trailing(std::string_view what, std::string_view t, const char* stop) {
  const std::size_t used = static_cast<std::size_t>(stop - t.data());
  return Status::parse_error(std::string(what) + " (unexpected '" + std::string(t.substr(used)) + "' after '" +
                             std::string(t.substr(0, used)) + "')");
}
}  // namespace text_detail

/// The double written in the whole of `text` (see the grammar in the file comment).
/// Errors: parse_error "empty field, expected a number", "not a number", "not a number
/// (unexpected 'x' after '1.5')", "not a finite number (NaN and infinity are not accepted)";
/// out_of_domain "number out of the range of double (|x| < 1.8e308)", "number below the smallest
/// double (|x| >= 4.9e-324, or write 0)".
inline Result<double> parse_double(std::string_view text) {
  if (text.empty()) return Status::parse_error("empty field, expected a number");
  const std::string_view t = text_detail::drop_plus(text);
  const std::size_t s = t[0] == '-' ? 1 : 0;
  if (s < t.size() && (ascii_lower(t[s]) == 'i' || ascii_lower(t[s]) == 'n'))
    return Status::parse_error("not a finite number (NaN and infinity are not accepted)");
  if (s >= t.size() || !(text_detail::is_digit(t[s]) || t[s] == '.')) return Status::parse_error("not a number");
  double v = 0.0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  if (r.ec == std::errc::result_out_of_range) {
    if (text_detail::decimal_magnitude(t) < 0)
      return Status::out_of_domain("number below the smallest double (|x| >= 4.9e-324, or write 0)");
    return Status::out_of_domain("number out of the range of double (|x| < 1.8e308)");
  }
  if (r.ec != std::errc() || r.ptr == t.data()) return Status::parse_error("not a number");
  if (r.ptr != t.data() + t.size()) return text_detail::trailing("not a number", t, r.ptr);
  return v;
}

/// The integer written in the whole of `text` (`[+|-] digits`), in [lo, hi].
/// Errors: parse_error "empty field, expected an integer", "not an integer", "not an integer
/// (unexpected '.0' after '1')"; out_of_domain "integer out of range [lo, hi]".
inline Result<std::int64_t> parse_int64(std::string_view text, std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                                        std::int64_t hi = std::numeric_limits<std::int64_t>::max()) {
  if (text.empty()) return Status::parse_error("empty field, expected an integer");
  const std::string_view t = text_detail::drop_plus(text);
  auto range = [&] {
    return Status::out_of_domain("integer out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  };
  std::int64_t v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v, 10);
  if (r.ec == std::errc::result_out_of_range) return range();
  if (r.ec != std::errc() || r.ptr == t.data()) return Status::parse_error("not an integer");
  if (r.ptr != t.data() + t.size()) return text_detail::trailing("not an integer", t, r.ptr);
  if (v < lo || v > hi) return range();
  return v;
}

/// As parse_int64, for an int in [lo, hi] (default: the range of int).
inline Result<int> parse_int(std::string_view text, int lo = std::numeric_limits<int>::min(),
                             int hi = std::numeric_limits<int>::max()) {
  auto v = parse_int64(text, lo, hi);
  if (!v) return v.status();
  return static_cast<int>(*v);
}

/// Appends the shortest text that reads back (parse_double; any "C"-locale reader) to exactly
/// `v`, e.g. "0.1", "5e-324", "-0", "1.7976931348623157e+308"; non-finite values as "inf", "-inf",
/// "nan" (which parse_double rejects).
inline void append_double(double v, std::string* out) {
  char buf[32];  // the longest shortest form is 24 characters ("-2.2250738585072014e-308")
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out->append(buf, r.ec == std::errc() ? r.ptr : buf);
}

/// The shortest round-trip text of `v` (see append_double).
inline std::string format_double(double v) {
  std::string s;
  append_double(v, &s);
  return s;
}

/// A number as text for messages: integers as std::to_string; floating values by their shortest
/// round-trip form in their own type (format_double for double), so 1e-05 stays "1e-05" and 0.25
/// is "0.25" in every locale (std::to_string uses "%f": "0.000010", and the C locale's decimal
/// point).
template <class T>
std::string to_text(T v) {
  if constexpr (std::is_same_v<T, float> || std::is_same_v<T, long double>) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ec == std::errc() ? r.ptr : buf);
  } else if constexpr (std::is_floating_point_v<T>) {
    return format_double(v);
  } else {
    return std::to_string(v);
  }
}

namespace text_detail {
/// snprintf of one conversion `spec` with its '*' arguments, appended to out; for floating
/// conversions the current C locale's decimal point is put back to '.'.
template <class V>
void format_one(std::string* out, const char* spec, int nstar, const int* star, V v, bool floating) {
  char buf[256];
  auto call = [&](char* b, std::size_t size) {
    if (nstar == 0) return std::snprintf(b, size, spec, v);
    if (nstar == 1) return std::snprintf(b, size, spec, star[0], v);
    return std::snprintf(b, size, spec, star[0], star[1], v);
  };
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wformat-nonliteral"
#endif
  int n = call(buf, sizeof buf);
  if (n < 0) return;
  std::string piece;
  if (static_cast<std::size_t>(n) < sizeof buf) {
    piece.assign(buf, static_cast<std::size_t>(n));
  } else {
    piece.assign(static_cast<std::size_t>(n) + 1, '\0');
    n = call(piece.data(), piece.size());
    piece.resize(n < 0 ? 0 : static_cast<std::size_t>(n));
  }
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif
  if (floating) {
    const char* dp = std::localeconv()->decimal_point;
    if (dp != nullptr && dp[0] != '\0' && std::strcmp(dp, ".") != 0) {
      const auto at = piece.find(dp);
      if (at != std::string::npos) piece.replace(at, std::strlen(dp), ".");
    }
  }
  out->append(piece);
}
}  // namespace text_detail

/// printf-style formatting into a std::string, independent of the C locale: the decimal point of
/// %f %e %g %a is always '.'. Supports every C99 conversion but %n (flags - + space # 0, width and
/// precision as digits or '*', length hh h l ll j z t L); the grouping flag ' is ignored (no
/// thousands separators). An unknown conversion is copied to the output as written.
inline std::string vformat(const char* fmt, std::va_list args) {
  std::string out;
  if (fmt == nullptr) return out;
  const char* f = fmt;
  while (*f != '\0') {
    if (*f != '%') {
      const char* lit = f;
      while (*f != '\0' && *f != '%') ++f;
      out.append(lit, static_cast<std::size_t>(f - lit));
      continue;
    }
    if (f[1] == '%') {
      out += '%';
      f += 2;
      continue;
    }
    const char* start = f++;
    char spec[40];
    std::size_t k = 0;
    spec[k++] = '%';
    auto keep = [&](char c) {
      if (k + 2 < sizeof spec) spec[k++] = c;
    };
    while (*f != '\0' && std::strchr("-+ #0'", *f) != nullptr) {
      if (*f != '\'') keep(*f);
      ++f;
    }
    int star[2] = {0, 0};
    int nstar = 0;
    auto width_or_precision = [&]() {
      if (*f == '*') {
        star[nstar++] = va_arg(args, int);
        keep('*');
        ++f;
      } else {
        while (*f >= '0' && *f <= '9') keep(*f++);
      }
    };
    width_or_precision();
    if (*f == '.') {
      keep(*f++);
      width_or_precision();
    }
    enum class Len { kNone, kHH, kH, kL, kLL, kJ, kZ, kT, kLD } len = Len::kNone;
    if (f[0] == 'h' && f[1] == 'h') len = Len::kHH, keep('h'), keep('h'), f += 2;
    else if (f[0] == 'l' && f[1] == 'l') len = Len::kLL, keep('l'), keep('l'), f += 2;
    else if (*f == 'h') len = Len::kH, keep(*f++);
    else if (*f == 'l') len = Len::kL, keep(*f++);
    else if (*f == 'j') len = Len::kJ, keep(*f++);
    else if (*f == 'z') len = Len::kZ, keep(*f++);
    else if (*f == 't') len = Len::kT, keep(*f++);
    else if (*f == 'L') len = Len::kLD, keep(*f++);
    const char conv = *f;
    if (conv == '\0') {
      out.append(start);
      break;
    }
    ++f;
    keep(conv);
    spec[k] = '\0';
    switch (conv) {
      case 'd':
      case 'i':
        if (len == Len::kL) text_detail::format_one(&out, spec, nstar, star, va_arg(args, long), false);
        else if (len == Len::kLL) text_detail::format_one(&out, spec, nstar, star, va_arg(args, long long), false);
        else if (len == Len::kJ) text_detail::format_one(&out, spec, nstar, star, va_arg(args, std::intmax_t), false);
        else if (len == Len::kZ || len == Len::kT) text_detail::format_one(&out, spec, nstar, star, va_arg(args, std::ptrdiff_t), false);
        else text_detail::format_one(&out, spec, nstar, star, va_arg(args, int), false);
        break;
      case 'u':
      case 'o':
      case 'x':
      case 'X':
        if (len == Len::kL) text_detail::format_one(&out, spec, nstar, star, va_arg(args, unsigned long), false);
        else if (len == Len::kLL) text_detail::format_one(&out, spec, nstar, star, va_arg(args, unsigned long long), false);
        else if (len == Len::kJ) text_detail::format_one(&out, spec, nstar, star, va_arg(args, std::uintmax_t), false);
        else if (len == Len::kZ || len == Len::kT) text_detail::format_one(&out, spec, nstar, star, va_arg(args, std::size_t), false);
        else text_detail::format_one(&out, spec, nstar, star, va_arg(args, unsigned), false);
        break;
      case 'c':
        text_detail::format_one(&out, spec, nstar, star, va_arg(args, int), false);
        break;
      case 'f':
      case 'F':
      case 'e':
      case 'E':
      case 'g':
      case 'G':
      case 'a':
      case 'A':
        if (len == Len::kLD) text_detail::format_one(&out, spec, nstar, star, va_arg(args, long double), true);
        else text_detail::format_one(&out, spec, nstar, star, va_arg(args, double), true);
        break;
      case 's':
        text_detail::format_one(&out, spec, nstar, star, va_arg(args, const char*), false);
        break;
      case 'p':
        text_detail::format_one(&out, spec, nstar, star, va_arg(args, void*), false);
        break;
      default:
        out.append(start, static_cast<std::size_t>(f - start));
    }
  }
  return out;
}

/// printf-style formatting, locale independent (see vformat), e.g.
/// `format("%.3f m", 1.5)` is "1.500 m" also after `setlocale(LC_ALL, "de_DE.UTF-8")`.
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
#endif
inline std::string format(const char* fmt, ...) {
  std::va_list args;
  va_start(args, fmt);
  std::string out = vformat(fmt, args);
  va_end(args);
  return out;
}

// ---------------------------------------------------------------------------------------------
// Fields, tokens, lines

/// One whitespace-separated field of a line.
struct Field {
  std::string_view text;
  int column = 0;  ///< 1-based byte column of its first character in the line
  int index = 0;   ///< 1-based field number
};

/// Splits `line` at whitespace into `out` (cleared first; its capacity is reused).
inline void split_fields(std::string_view line, std::vector<Field>* out) {
  out->clear();
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i >= line.size()) break;
    const std::size_t b = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    out->push_back({line.substr(b, i - b), static_cast<int>(b) + 1, static_cast<int>(out->size()) + 1});
  }
}

/// The whitespace-separated fields of `line`.
inline std::vector<Field> split_fields(std::string_view line) {
  std::vector<Field> out;
  split_fields(line, &out);
  return out;
}

/// Whitespace-separated tokens of a whole text with their 1-based line and column, for formats in
/// which line breaks carry no meaning (BAL). Views into the text; no allocation.
class Tokens {
 public:
  explicit Tokens(std::string_view text) noexcept : text_(text) {}

  /// The next token; false at the end of the text.
  bool next(std::string_view* token) noexcept {
    const char* p = text_.data();
    const std::size_t n = text_.size();
    std::size_t i = pos_;
    while (i < n && is_space(p[i])) {
      if (p[i] == '\n') {
        ++line_;
        line_start_ = i + 1;
      }
      ++i;
    }
    if (i >= n) {
      pos_ = n;
      return false;
    }
    const std::size_t b = i;
    while (i < n && !is_space(p[i])) ++i;
    pos_ = i;
    token_line_ = line_;
    token_column_ = static_cast<int>(b - line_start_) + 1;
    *token = std::string_view(p + b, i - b);
    return true;
  }
  /// Line and column of the token last returned (0 before the first).
  int line() const noexcept { return token_line_; }
  int column() const noexcept { return token_column_; }
  /// The line the scan has reached (after next() returned false: the last line), for messages
  /// such as "file truncated".
  int end_line() const noexcept { return line_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0, line_start_ = 0;
  int line_ = 1, token_line_ = 0, token_column_ = 0;
};

/// The lines of a text, without their "\n" or "\r\n".
class Lines {
 public:
  explicit Lines(std::string_view text) noexcept : text_(text) {}

  /// The next line; false at the end of the text (an empty text has no line, "a\n" one).
  bool next(std::string_view* line) noexcept {
    if (pos_ >= text_.size()) return false;
    std::size_t e = text_.find('\n', pos_);
    if (e == std::string_view::npos) e = text_.size();
    std::string_view l = text_.substr(pos_, e - pos_);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    pos_ = e + 1;
    ++number_;
    *line = l;
    return true;
  }
  /// 1-based number of the line last returned (0 before the first).
  int number() const noexcept { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

/// Calls `f(line_number, line)` for every line of `text` (see Lines) until f returns an error
/// Status, which is returned.
template <class F>
Status for_each_line(std::string_view text, F&& f) {
  Lines lines(text);
  std::string_view l;
  while (lines.next(&l))
    if (Status s = f(lines.number(), l); !s.ok()) return s;
  return {};
}

// ---------------------------------------------------------------------------------------------
// Files

/// The whole content of `file` (binary, no line-end translation). io_error naming the path and
/// `what` it should be ("BAL file"): "<path>: cannot open <what> for reading (no such file)",
/// "<path>: is a directory, expected a <what>", "<path>: read error in <what>".
inline Result<std::string> read_file(const std::filesystem::path& file, std::string_view what = "file") {
  const std::string w(what);
  std::error_code ec;
  const auto st = std::filesystem::status(file, ec);
  if (std::filesystem::is_directory(st)) return Status::io_error(file.string() + ": is a directory, expected a " + w);
  std::ifstream in(file, std::ios::binary);
  if (!in)
    return Status::io_error(file.string() + ": cannot open " + w + " for reading" +
                            (st.type() == std::filesystem::file_type::not_found ? " (no such file)" : ""));
  std::string out;
  if (std::filesystem::is_regular_file(st)) {
    const auto size = std::filesystem::file_size(file, ec);
    if (!ec) out.reserve(static_cast<std::size_t>(size));
  }
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) out.append(buf, static_cast<std::size_t>(in.gcount()));
  if (in.bad()) return Status::io_error(file.string() + ": read error in " + w);
  return out;
}

/// Writes `text` to `file` (replacing it; the folder must exist). io_error naming the path and
/// `what`: "<path>: cannot open <what> for writing", "<path>: write error in <what>".
inline Status write_file(const std::filesystem::path& file, std::string_view text, std::string_view what = "file") {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) return Status::io_error(file.string() + ": cannot open " + std::string(what) + " for writing");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.flush();
  if (!out) return Status::io_error(file.string() + ": write error in " + std::string(what));
  return {};
}

}  // namespace iso::core
