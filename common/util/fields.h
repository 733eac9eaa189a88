// What a configuration's one field list is made of: each field's allowed range, and the JSON
// form of a field (enums as their names). Each configuration (ModelConfig, MasterConfig) lists
// its fields once, in a visit function; its JSON, its flags, its help and its range checks all
// come from that list.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <concepts>
#include <type_traits>

#include <nlohmann/json.hpp>

namespace bipedevo {

// The closed interval a field must lie in.
template <typename T>
struct Range {
  T min;
  T max;
};
// Deduces Range<T> from its two bounds (compilers without aggregate deduction need it).
template <typename T>
Range(T, T) -> Range<T>;

// A field any value of its type may take (names, flags, enums).
struct Unbounded {};
// A boolean set by its flag alone (`--allow-null-workers`), without a value.
struct Switch {};

// Throws std::invalid_argument: "<what> <name> must be in [min, max], got value".
template <typename T>
void require_in(const std::string& what, const char* name, const T& value, const Range<T>& range) {
  if (!(value >= range.min && value <= range.max)) {
    std::ostringstream out;
    out << what << name << " must be in [" << range.min << ", " << range.max << "], got " << value;
    throw std::invalid_argument(out.str());
  }
}
template <typename T>
void require_in(const std::string&, const char*, const T&, Unbounded) {}
template <typename T>
void require_in(const std::string&, const char*, const T&, Switch) {}

// A field chosen among names: an enum, or a type like Controller whose values are registered by
// name. Either has a to_string and a from_string(text, value) (found by argument lookup).
template <typename T>
concept NamedChoice = std::is_enum_v<T> || requires(T value, const std::string& text) {
  { to_string(value) } -> std::convertible_to<std::string>;
  from_string(text, value);
};

// A field's JSON: named choices as their names (to_string), everything else as itself.
template <typename T>
nlohmann::json field_to_json(const T& value) {
  if constexpr (NamedChoice<T>) {
    return to_string(value);
  } else {
    return value;
  }
}

// Reads a field back, refusing a value of the wrong JSON type with a message naming the field.
template <typename T>
void field_from_json(const nlohmann::json& j, const std::string& what, const char* name, T& value) {
  if constexpr (NamedChoice<T>) {
    if (!j.is_string()) throw std::invalid_argument(what + name + " must be a string, got " + j.dump());
    from_string(j.get<std::string>(), value);
  } else if constexpr (std::is_same_v<T, bool>) {
    if (!j.is_boolean()) throw std::invalid_argument(what + name + " must be true or false, got " + j.dump());
    value = j.get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    if (!j.is_number_integer()) throw std::invalid_argument(what + name + " must be an integer, got " + j.dump());
    value = j.get<T>();
  } else if constexpr (std::is_arithmetic_v<T>) {
    if (!j.is_number()) throw std::invalid_argument(what + name + " must be a number, got " + j.dump());
    value = j.get<T>();
  } else {
    if (!j.is_string()) throw std::invalid_argument(what + name + " must be a string, got " + j.dump());
    value = j.get<T>();
  }
}

}  // namespace bipedevo
