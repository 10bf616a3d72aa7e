// Small text helpers of the scenario loader (private to scenario/src).
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "skinsim/scenario/number_text.h"
#include "skinsim/scenario/suggest.h"

namespace skinsim::scenario::detail {

// Six significant digits, for values computed inside a message ("9.74659e-05").
inline std::string format_short(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

using scenario::format_number;

// The "did you mean" helpers (public: the study loader shares them).
using scenario::closest;
using scenario::edit_distance;
using scenario::quoted_list;

}  // namespace skinsim::scenario::detail
