#pragma once
/// \file
/// `Status`: ok, or an error code with a human-readable message naming what, where and which value.
/// `Result<V>`: a value or an error Status. Library code never throws for numerical or input
/// failures, never prints and never aborts; it returns one of these.

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace iso::core {

/// Error categories. Messages carry the detail; codes let callers branch.
enum class StatusCode {
  kOk = 0,
  kInvalidArgument,   ///< a value violates a precondition (negative sigma, NaN, wrong size)
  kOutOfDomain,       ///< input outside a model's domain (latitude > 90 deg, point behind camera)
  kNotConverged,      ///< an iteration stopped before its tolerance
  kRankDeficient,     ///< normal equations singular: missing datum or unobservable parameter
  kNumericalFailure,  ///< divergence, non-finite result
  kParseError,        ///< malformed input text
  kIoError,           ///< file could not be opened/read/written
  kNotFound,          ///< a named entity does not exist (unknown camera model, point id)
  kUnsupported,       ///< a valid request this build cannot serve
};

/// Stable, lower-case name of a code ("invalid_argument", ...).
constexpr const char* to_string(StatusCode code) noexcept {
  switch (code) {
    case StatusCode::kOk: return "ok";
    case StatusCode::kInvalidArgument: return "invalid_argument";
    case StatusCode::kOutOfDomain: return "out_of_domain";
    case StatusCode::kNotConverged: return "not_converged";
    case StatusCode::kRankDeficient: return "rank_deficient";
    case StatusCode::kNumericalFailure: return "numerical_failure";
    case StatusCode::kParseError: return "parse_error";
    case StatusCode::kIoError: return "io_error";
    case StatusCode::kNotFound: return "not_found";
    case StatusCode::kUnsupported: return "unsupported";
  }
  return "unknown";
}

/// Outcome of an operation. Cheap when ok (no allocation); `[[nodiscard]]` so it is not ignored.
class [[nodiscard]] Status {
 public:
  Status() noexcept = default;  ///< ok
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status ok_status() noexcept { return Status(); }
  static Status invalid_argument(std::string m) { return {StatusCode::kInvalidArgument, std::move(m)}; }
  static Status out_of_domain(std::string m) { return {StatusCode::kOutOfDomain, std::move(m)}; }
  static Status not_converged(std::string m) { return {StatusCode::kNotConverged, std::move(m)}; }
  static Status rank_deficient(std::string m) { return {StatusCode::kRankDeficient, std::move(m)}; }
  static Status numerical_failure(std::string m) { return {StatusCode::kNumericalFailure, std::move(m)}; }
  static Status parse_error(std::string m) { return {StatusCode::kParseError, std::move(m)}; }
  static Status io_error(std::string m) { return {StatusCode::kIoError, std::move(m)}; }
  static Status not_found(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
  static Status unsupported(std::string m) { return {StatusCode::kUnsupported, std::move(m)}; }

  bool ok() const noexcept { return code_ == StatusCode::kOk; }
  explicit operator bool() const noexcept { return ok(); }
  StatusCode code() const noexcept { return code_; }
  const std::string& message() const noexcept { return message_; }

  /// "ok" or "<code>: <message>".
  std::string to_string() const {
    if (ok()) return "ok";
    return std::string(iso::core::to_string(code_)) + ": " + message_;
  }

  /// Prefix the message with context ("reading cams.txt: ...") and return *this for chaining.
  Status& with_context(const std::string& context) {
    if (!ok()) message_ = context + ": " + message_;
    return *this;
  }

  /// Ignore explicitly (documents intent where a status is really irrelevant).
  void ignore() const noexcept {}

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

/// A value of type V or an error Status (never both). Minimal `expected` for C++17.
template <class V>
class [[nodiscard]] Result {
 public:
  Result(V value) : data_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(Status status) : data_(std::move(status)) {  // NOLINT(google-explicit-constructor)
    if (std::get<Status>(data_).ok())
      data_ = Status(StatusCode::kInvalidArgument, "Result constructed from an ok Status without a value");
  }

  bool ok() const noexcept { return std::holds_alternative<V>(data_); }
  explicit operator bool() const noexcept { return ok(); }

  /// The value; precondition ok().
  const V& value() const& { return std::get<V>(data_); }
  V& value() & { return std::get<V>(data_); }
  V&& value() && { return std::get<V>(std::move(data_)); }
  const V& operator*() const& { return value(); }
  V& operator*() & { return value(); }
  const V* operator->() const { return &value(); }
  V* operator->() { return &value(); }

  /// The status: ok when a value is held.
  Status status() const { return ok() ? Status() : std::get<Status>(data_); }

  V value_or(V fallback) const { return ok() ? value() : std::move(fallback); }

 private:
  std::variant<V, Status> data_;
};

}  // namespace iso::core
