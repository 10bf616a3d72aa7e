// The spellings of an enum's values: one table per enum, next to the enum in its parameter
// header. The scenario loader reads a choice key through it (ParamVisitor::choice); every
// other place that needs the text (reports, JSON) looks it up here.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <utility>

namespace skinsim {

template <class E, std::size_t N>
using NameTable = std::array<std::pair<std::string_view, E>, N>;

// The spelling of `e` ("" if the table lacks it).
template <class E, std::size_t N>
constexpr std::string_view name_of(const NameTable<E, N>& names, E e) {
  for (const auto& [name, value] : names)
    if (value == e) return name;
  return {};
}

// The value spelt `name`, or nullopt.
template <class E, std::size_t N>
constexpr std::optional<E> value_of(const NameTable<E, N>& names, std::string_view name) {
  for (const auto& [n, value] : names)
    if (n == name) return value;
  return std::nullopt;
}

}  // namespace skinsim
