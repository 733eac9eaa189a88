// The one convention for "a value, or why not": what crosses a boundary (bytes from a socket, a
// worker's result) is checked into either the value or a message naming the problem.
// Exceptions stay for start-up, configuration and I/O (STYLE.md, "Errors").
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace bipedevo {

template <typename T>
struct Checked {
  std::optional<T> value;
  std::string error;  // set exactly when value is empty

  static Checked ok(T v) { return Checked{std::move(v), {}}; }
  static Checked refused(std::string why) { return Checked{std::nullopt, std::move(why)}; }
  explicit operator bool() const { return value.has_value(); }
  const T& operator*() const { return *value; }
  const T* operator->() const { return &*value; }
};

}  // namespace bipedevo
