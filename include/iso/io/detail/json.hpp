#pragma once
/// \file
/// Checked access to nlohmann::json values with key paths in the messages (private to io).
/// Nothing here throws: parse errors are located (line:column), wrong types, unknown keys and
/// out-of-domain numbers are `core::InputError`s whose field is the key path (`observations.image.sigma_px`).

#include <cmath>
#include <cstddef>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "iso/core/input_error.hpp"
#include "iso/core/status.hpp"
#include "iso/core/text.hpp"
#include "iso/io/detail/text.hpp"

namespace iso::io::detail {

using Json = nlohmann::json;

/// Parses JSON text (comments allowed). Errors: parse_error at line:column of `source`.
template <class Lazy = void>
core::Result<Json> parse_json(const std::string& text, const std::string& source) {
  try {
    Json j = Json::parse(text, nullptr, /*allow_exceptions=*/false, /*ignore_comments=*/true);
    if (!j.is_discarded()) return j;
    // Locate the error: parse again with exceptions (caught here) to learn the byte offset.
    std::size_t byte = 0;
    std::string what = "malformed JSON";
    try {
      const Json again = Json::parse(text, nullptr, true, true);
      (void)again;
    } catch (const nlohmann::json::parse_error& e) {
      byte = e.byte;
      what = e.what();
      const auto p = what.find("syntax error");
      if (p != std::string::npos) what = what.substr(p);
    }
    int line = 1, col = 1;
    for (std::size_t k = 0; k + 1 < byte && k < text.size(); ++k) {
      if (text[k] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
      }
    }
    return core::input_error(source, line, col, "", "", "invalid JSON: " + what).to_status();
  } catch (const nlohmann::json::out_of_range& e) {
    // a number that does not fit a double (e.g. 1e999): the exception names the literal, not its
    // place; locate its first occurrence as a token of the text
    const std::string what = e.what();
    const auto q0 = what.find('\''), q1 = q0 == std::string::npos ? q0 : what.find('\'', q0 + 1);
    std::string token;
    if (q1 != std::string::npos) token = what.substr(q0 + 1, q1 - q0 - 1);
    int line = 0, col = 0;
    if (!token.empty()) {
      auto is_num = [](char ch) { return (ch >= '0' && ch <= '9') || ch == '.' || ch == 'e' || ch == 'E' || ch == '+' || ch == '-'; };
      for (std::size_t at = text.find(token); at != std::string::npos; at = text.find(token, at + 1)) {
        const bool starts = at == 0 || !is_num(text[at - 1]);
        const bool ends = at + token.size() >= text.size() || !is_num(text[at + token.size()]);
        if (!starts || !ends) continue;
        line = 1;
        col = 1;
        for (std::size_t k = 0; k < at; ++k) {
          if (text[k] == '\n') {
            ++line;
            col = 1;
          } else {
            ++col;
          }
        }
        break;
      }
    }
    return core::input_error(source, line, col, "", token, "invalid JSON: number out of the range of a double").to_status();
  } catch (const std::exception& e) {
    return core::input_error(source, 0, 0, "", "", std::string("invalid JSON: ") + e.what()).to_status();
  }
}

inline std::string join(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

/// Short text of a value for messages (at most 60 characters).
template <class Lazy = void>
std::string short_dump(const Json& v) {
  std::string s;
  try {
    s = v.is_string() ? v.get<std::string>() : v.dump();
  } catch (const std::exception&) {
    s = "?";
  }
  if (s.size() > 60) s = s.substr(0, 57) + "...";
  return s;
}

inline const char* type_name(const Json& v) {
  if (v.is_null()) return "null";
  if (v.is_boolean()) return "a boolean";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "a value";
}

/// Builds located errors for one JSON source (a file).
template <class Lazy = void>
struct JsonReaderT {
  std::string source;

  core::Status error(const std::string& path, const Json* v, const std::string& message,
                     core::StatusCode code = core::StatusCode::kInvalidArgument) const {
    return core::input_error(source, 0, 0, path, v != nullptr ? short_dump(*v) : "", message, code).to_status();
  }

  /// `j` must be an object whose keys are all in `allowed`.
  core::Status object(const Json& j, const std::string& path, const std::vector<std::string>& allowed) const {
    if (!j.is_object()) return error(path.empty() ? "(top level)" : path, &j, std::string("expected an object, got ") + type_name(j));
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool ok = false;
      for (const auto& a : allowed) ok = ok || it.key() == a;
      if (!ok) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        return error(join(path, it.key()), nullptr, "unknown key (valid here: " + list + ")");
      }
    }
    return {};
  }

  enum class Domain { kAny, kPositive, kNonNegative };

  /// Optional number `key` of object `j` (left unchanged when absent).
  core::Status number(const Json& j, const std::string& path, const char* key, double* out, Domain d = Domain::kAny,
                      bool required = false) const {
    const std::string p = join(path, key);
    if (!j.contains(key)) return required ? error(p, nullptr, "required key is missing") : core::Status();
    const Json& v = j.at(key);
    if (!v.is_number()) return error(p, &v, std::string("expected a number, got ") + type_name(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) return error(p, &v, "not a finite number");
    if (d == Domain::kPositive && !(x > 0)) return error(p, &v, "must be > 0");
    if (d == Domain::kNonNegative && !(x >= 0)) return error(p, &v, "must be >= 0");
    *out = x;
    return {};
  }
  core::Status integer(const Json& j, const std::string& path, const char* key, int* out, int lo, int hi,
                       bool required = false) const {
    const std::string p = join(path, key);
    if (!j.contains(key)) return required ? error(p, nullptr, "required key is missing") : core::Status();
    const Json& v = j.at(key);
    if (!v.is_number_integer()) return error(p, &v, std::string("expected an integer, got ") + type_name(v));
    const auto x = v.get<long long>();
    if (x < lo || x > hi) return error(p, &v, "must be in [" + core::to_text(lo) + ", " + core::to_text(hi) + "]");
    *out = static_cast<int>(x);
    return {};
  }
  core::Status boolean(const Json& j, const std::string& path, const char* key, bool* out) const {
    if (!j.contains(key)) return {};
    const Json& v = j.at(key);
    if (!v.is_boolean()) return error(join(path, key), &v, std::string("expected true or false, got ") + type_name(v));
    *out = v.get<bool>();
    return {};
  }
  core::Status string(const Json& j, const std::string& path, const char* key, std::string* out,
                      bool required = false) const {
    const std::string p = join(path, key);
    if (!j.contains(key)) return required ? error(p, nullptr, "required key is missing") : core::Status();
    const Json& v = j.at(key);
    if (!v.is_string()) return error(p, &v, std::string("expected a string, got ") + type_name(v));
    *out = v.get<std::string>();
    if (out->empty()) return error(p, &v, "must not be empty");
    return {};
  }
  /// A number (all three components) or an array of three numbers.
  core::Status vec3(const Json& j, const std::string& path, const char* key, Eigen::Vector3d* out, Domain d,
                    bool* present = nullptr) const {
    if (present != nullptr) *present = false;
    if (!j.contains(key)) return {};
    const std::string p = join(path, key);
    const Json& v = j.at(key);
    Eigen::Vector3d x;
    if (v.is_number()) {
      x.setConstant(v.get<double>());
    } else if (v.is_array() && v.size() == 3 && v[0].is_number() && v[1].is_number() && v[2].is_number()) {
      for (int k = 0; k < 3; ++k) x[k] = v[static_cast<std::size_t>(k)].get<double>();
    } else {
      return error(p, &v, "expected a number or an array of three numbers");
    }
    if (!x.allFinite()) return error(p, &v, "not finite");
    if (d == Domain::kPositive && !(x.minCoeff() > 0)) return error(p, &v, "must be > 0");
    if (d == Domain::kNonNegative && !(x.minCoeff() >= 0)) return error(p, &v, "must be >= 0");
    *out = x;
    if (present != nullptr) *present = true;
    return {};
  }
};

/// JSON number that reads back exactly (nlohmann writes doubles with max_digits10 round trip).
inline Json json_vec3(const Eigen::Vector3d& v) { return Json::array({v[0], v[1], v[2]}); }

using JsonReader = JsonReaderT<>;

}  // namespace iso::io::detail
