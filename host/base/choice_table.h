#pragma once
// The spelling of an enumerated value: one table per enum, so that what is read and what is
// written always agree. Every enumerated campaign key, outcome, event and class name uses one.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace eglider {

template <class Enum>
struct Choice {
  std::string_view name;
  Enum value;
};

template <class Enum, std::size_t N>
using ChoiceTable = std::array<Choice<Enum>, N>;

template <class Enum, std::size_t N>
std::vector<std::string_view> choice_names(const ChoiceTable<Enum, N>& table) {
  std::vector<std::string_view> names;
  for (const auto& choice : table)
    names.push_back(choice.name);
  return names;
}

template <class Enum, std::size_t N>
std::string_view choice_name(const ChoiceTable<Enum, N>& table, Enum value) {
  for (const auto& choice : table) {
    if (choice.value == value)
      return choice.name;
  }
  return "?";
}

// The spellings as strings, for CLI11's IsMember check of an option.
template <class Enum, std::size_t N>
std::vector<std::string> choice_list_strings(const ChoiceTable<Enum, N>& table) {
  const std::vector<std::string_view> names = choice_names(table);
  return {names.begin(), names.end()};
}

// The enum value spelled `name`, or nothing.
template <class Enum, std::size_t N>
std::optional<Enum> find_choice(const ChoiceTable<Enum, N>& table, std::string_view name) {
  for (const auto& choice : table) {
    if (choice.name == name)
      return choice.value;
  }
  return std::nullopt;
}

// "a, b or c": the valid spellings, for messages.
template <class Enum, std::size_t N>
std::string choice_list(const ChoiceTable<Enum, N>& table) {
  std::string text;
  for (std::size_t k = 0; k < N; ++k) {
    text += (k == 0 ? "" : k + 1 == N ? " or " : ", ") + std::string(table[k].name);
  }
  return text;
}

}  // namespace eglider
