// What a kind "worlds" case records (private to sweep/src): the names of its path series
// in the case file, and how a run's result is judged against the world's label.
#pragma once

#include <string>
#include <vector>

#include "skinsim/scheduler/cosim.h"
#include "skinsim/sweep/case_evaluator.h"

namespace skinsim::sweep::detail {

// Series of a failed case's path (degrees, seconds; DPP mode as 0 move_to_target,
// 1 follow, 2 reached, 3 unreachable) and of its hit and leave points.
inline constexpr const char* kPathT = "path_t_s";
inline constexpr const char* kPathTheta1 = "path_theta1_deg";
inline constexpr const char* kPathTheta2 = "path_theta2_deg";
inline constexpr const char* kPathMode = "path_mode";
inline constexpr const char* kHitTheta1 = "hit_theta1_deg";
inline constexpr const char* kHitTheta2 = "hit_theta2_deg";
inline constexpr const char* kLeaveTheta1 = "leave_theta1_deg";
inline constexpr const char* kLeaveTheta2 = "leave_theta2_deg";

// What a world's run got: its last leg's outcome (the run's without legs).
scenario::LegOutcome world_got(const scheduler::CosimResult& r);
// correct | wrong | timeout | contact | error: contact if the arm touched an obstacle (or
// the clearance reached 0), else timeout, else error for a run that ended in an error or
// was aborted, else correct when the leg's result is the expected label, else wrong.
std::string world_outcome(scenario::LegOutcome expected, const scheduler::CosimResult& r);

// The path record as series: points at least 0.2 deg apart (or at a mode change; the first
// and last always), at most 6000, degrees rounded to 0.001 and times to 1 ms.
std::vector<std::pair<std::string, std::vector<double>>> path_series(
    const scheduler::CosimResult& r);

// A series of a record by name (empty when absent).
const std::vector<double>& series_of(const CaseMetrics& m, const std::string& name);
// A label of a record by name ("" when absent).
std::string label_of(const CaseMetrics& m, const std::string& name);
// A value of a record by name (NaN when absent).
double value_of(const CaseMetrics& m, const std::string& name);

}  // namespace skinsim::sweep::detail
