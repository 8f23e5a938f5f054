// The tools' one error type (wmr::io, wmr::urdf, wmr::tools and the apps):
// a function that can fail returns an Error (empty = success) or a
// Result<T> (a value, or an Error). The message is one line, without a
// program prefix; the apps print it as "<app>: error: <message>" (through
// wmr::printable, so control characters of quoted input are escaped) and exit 2
// for bad input, 1 for a failure of the machine (a write that failed).
#pragma once

#include <optional>
#include <string>
#include <type_traits>
#include <utility>

namespace wmr {

class [[nodiscard]] Error {
 public:
  Error() = default;  ///< success
  explicit Error(std::string message) : message_(std::move(message)) {}

  bool ok() const noexcept { return message_.empty(); }
  explicit operator bool() const noexcept { return !message_.empty(); }  ///< true: an error
  const std::string& message() const noexcept { return message_; }

  /// "<context>: <message>", keeping success a success.
  Error prefixed(const std::string& context) const { return ok() ? Error{} : Error(context + ": " + message_); }

 private:
  std::string message_;
};

/// A value, or the error that prevented it. T need not be default-constructible
/// (a plant); for one that is, value() of an error is T{} (as it always was).
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}     // NOLINT: implicit on purpose
  Result(Error error) : error_(std::move(error)) {  // NOLINT
    if constexpr (std::is_default_constructible<T>::value) value_.emplace();
  }
  bool ok() const noexcept { return error_.ok(); }
  const Error& error() const noexcept { return error_; }
  const T& value() const& noexcept { return *value_; }
  T& value() & noexcept { return *value_; }
  T&& value() && noexcept { return std::move(*value_); }

 private:
  std::optional<T> value_;
  Error error_;
};

}  // namespace wmr
