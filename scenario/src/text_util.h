// Small text helpers of the scenario loader (private to scenario/src).
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "skinsim/scenario/suggest.h"

namespace skinsim::scenario::detail {

// Shortest text that reads back to exactly `x` ("0.4318", "1e-14").
inline std::string format_number(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

// Six significant digits, for values computed inside a message ("9.74659e-05").
inline std::string format_short(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// The "did you mean" helpers (public: the study loader shares them).
using scenario::closest;
using scenario::edit_distance;
using scenario::quoted_list;

}  // namespace skinsim::scenario::detail
