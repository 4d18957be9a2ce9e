// Result<T>: a value or an Error, the one error model of the library.
//
// g++ 12 has no std::expected; this is the small subset the library needs.
// Fallible operations (parsing, loading, looking up a name, building a plan)
// return a Result whose Error names the operation and what was expected; only
// the command line turns an Error into a message and an exit status.
#pragma once

#include <cassert>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace colourconv {

// Whose the failure is, which the command line's exit status tells apart.
enum class ErrorKind : std::uint8_t {
  BadInput,  // an argument or an input is wrong (a value, a file's contents, a name)
  System,    // the system failed the operation: a read or write error, a full disk,
             // a permission refused, memory exhausted, a part of the installation missing
};

struct Error {
  std::string message;  // one line: what was wrong, where, what was expected
  ErrorKind kind = ErrorKind::BadInput;

  // The same error with `context` ("photo.png: ") in front of its message.
  Error prefixed(std::string_view context) const {
    return Error{std::string(context) + message, kind};
  }
};

// `message` + ": " + strerror(error), of the kind the errno says: a path
// that names nothing, or not a file or folder where one is needed (ENOENT,
// ENOTDIR, EISDIR, ENAMETOOLONG, ELOOP), is bad input; anything else — an
// I/O error, a full disk or quota, a read-only file system, a refused
// permission, no memory or descriptors — is the system's.
Error system_error(std::string message, int error);

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : state_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const noexcept { return state_.index() == 0; }
  explicit operator bool() const noexcept { return ok(); }

  const T& value() const& {
    assert(ok());
    return std::get<0>(state_);
  }
  T& value() & {
    assert(ok());
    return std::get<0>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(state_));
  }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const Error& error() const& {
    assert(!ok());
    return std::get<1>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

}  // namespace colourconv
