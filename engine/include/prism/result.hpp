// Errors as values: Prism never throws across its API (many engines build with
// -fno-exceptions). An Error names what failed: the Vulkan call, the file, the pass.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace prism {

struct Error {
  std::string message;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : storage_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : storage_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return std::holds_alternative<T>(storage_); }
  explicit operator bool() const { return ok(); }

  // Only on success (asserted): like std::expected, never throws.
  T& value() & { return *valuePointer(); }
  const T& value() const& { return *valuePointer(); }
  T&& value() && { return std::move(*valuePointer()); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  // Only on failure (asserted).
  const Error& error() const {
    assert(!ok());
    return *std::get_if<Error>(&storage_);
  }

 private:
  T* valuePointer() {
    assert(ok());
    return std::get_if<T>(&storage_);
  }
  const T* valuePointer() const {
    assert(ok());
    return std::get_if<T>(&storage_);
  }
  std::variant<T, Error> storage_;
};

// Result of an operation that produces nothing but can fail.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design

  bool ok() const { return !error_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const {
    assert(!ok());
    return *error_;
  }

 private:
  std::optional<Error> error_;
};

}  // namespace prism
