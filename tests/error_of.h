// The message of the exception `f` throws ("no error" when it throws none), for tests that
// check what an error says.
#pragma once

#include <exception>
#include <functional>
#include <string>

namespace bipedevo::testing_support {

inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace bipedevo::testing_support
