// The cross-field check every key table makes of an interval (private to scenario/src).
#pragma once

#include <string>

#include "skinsim/scenario/visitor.h"
#include "text_util.h"

namespace skinsim::scenario::detail {

// While reading: reports `lo_key` unless lo < hi (an interval that is empty or a point).
inline void check_less(ParamVisitor& v, const char* lo_key, double lo, const char* hi_key,
                       double hi) {
  if (v.reading() && !(lo < hi))
    v.error(lo_key, std::string("expected less than ") + hi_key + " (" + format_number(hi) +
                        "), got " + format_number(lo));
}

}  // namespace skinsim::scenario::detail
