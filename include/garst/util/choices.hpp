// The names of an enum's values, written once next to the enum (e.g. kInfeasiblePolicies in
// schedule/evaluator.hpp) and read by everything that shows or parses them: the files garst
// writes, the command line's choices and Python's arguments (docs/contributing.md#options).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace garst {

template <class E>
struct Choice {
  std::string_view name;
  E value;
};

template <class E, std::size_t N>
using Choices = std::array<Choice<E>, N>;

// The name of `value`; every value of the enum has one in its table.
template <class E, std::size_t N>
constexpr std::string_view name_of(const Choices<E, N>& choices, E value) {
  for (const Choice<E>& c : choices)
    if (c.value == value) return c.name;
  return "?";
}

// The value named `name` exactly, if there is one.
template <class E, std::size_t N>
constexpr std::optional<E> value_named(const Choices<E, N>& choices, std::string_view name) {
  for (const Choice<E>& c : choices)
    if (c.name == name) return c.value;
  return std::nullopt;
}

// "skip or visit", "reoptimise, insert or none": the names for a message.
template <class E, std::size_t N>
std::string names_text(const Choices<E, N>& choices) {
  std::string text;
  for (std::size_t k = 0; k < N; ++k)
    text += std::string(k == 0 ? "" : k + 1 == N ? " or " : ", ") + std::string(choices[k].name);
  return text;
}

}  // namespace garst
