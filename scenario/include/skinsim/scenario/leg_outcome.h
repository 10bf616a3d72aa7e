// How a leg of a run ended, and so the run's overall result: one enum for the scenario's
// expect.leg_results (read once at load through the name table), the co-simulation's
// report (scheduler::LegResult, CosimResult), the worlds' oracle labels and the studies.
// Its spelling lives only in the table; reports print it through to_string.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "skinsim/core/names.h"

namespace skinsim::scenario {

// kNone: the leg (or run) has not ended; it has no spelling, so no file can expect it.
enum class LegOutcome { kNone, kReached, kUnreachable, kCollision, kAborted, kTimeout };
inline constexpr NameTable<LegOutcome, 5> kLegOutcomeNames{
    {{"reached", LegOutcome::kReached},
     {"unreachable", LegOutcome::kUnreachable},
     {"collision", LegOutcome::kCollision},
     {"aborted", LegOutcome::kAborted},
     {"timeout", LegOutcome::kTimeout}}};

// The spelling of `o` ("" for kNone, as the reports have always printed an unended leg).
inline std::string to_string(LegOutcome o) { return std::string(name_of(kLegOutcomeNames, o)); }
// The outcome spelt `text`, or nullopt (kNone is never parsed).
constexpr std::optional<LegOutcome> parse_leg_outcome(std::string_view text) {
  return value_of(kLegOutcomeNames, text);
}
// The planner's own verdict on a leg (reached or unreachable), as opposed to the host's.
constexpr bool is_verdict(LegOutcome o) {
  return o == LegOutcome::kReached || o == LegOutcome::kUnreachable;
}
// A collision, timeout or abort ends the whole run, not just the leg.
constexpr bool ends_run(LegOutcome o) {
  return o == LegOutcome::kCollision || o == LegOutcome::kTimeout || o == LegOutcome::kAborted;
}

}  // namespace skinsim::scenario
