// Result<T>: the error policy of the library.
//
// Every fallible call returns Result<T> (or Status for calls that only can fail). A failure is a
// value with a message a user can act on: it names the file, the place (line, path index, ...)
// and the problem. Misuse of the API (an out-of-range index, a violated precondition) is an
// assertion, not an Error.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace dcshape {

/// A recoverable failure: bad input, a solver that did not converge, an I/O error.
struct Error {
  std::string message;  ///< complete, user-facing sentence(s): "file.xml:12: curve 3: ..."
};

/// Either a value of type T or an Error. Default-constructed Result<T> holds a default T.
template <class T>
class [[nodiscard]] Result {
 public:
  Result() : v_(T{}) {}
  Result(T value) : v_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    assert(ok());
    return std::get<0>(v_);
  }
  T& value() & {
    assert(ok());
    return std::get<0>(v_);
  }
  T&& value() && {
    assert(ok());
    return std::get<0>(std::move(v_));
  }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const Error& error() const {
    assert(!ok());
    return std::get<1>(v_);
  }

 private:
  std::variant<T, Error> v_;
};

/// Success or an Error, for calls that return nothing.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT
  static Status success() { return {}; }

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const {
    assert(!ok_);
    return error_;
  }

 private:
  Error error_;
  bool ok_ = true;
};

}  // namespace dcshape
