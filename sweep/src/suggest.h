// "Did you mean" for study files (private to sweep/src): the scenario loader's rule
// (skinsim/scenario/suggest.h), so both file kinds suggest alike.
#pragma once

#include "skinsim/scenario/suggest.h"

namespace skinsim::sweep::detail {

using scenario::closest;
using scenario::edit_distance;
using scenario::quoted_list;

}  // namespace skinsim::sweep::detail
