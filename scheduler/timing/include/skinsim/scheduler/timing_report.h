// Outputs of a timing verification: timing.json (every constraint: bound, worst observed,
// slack, pass/fail, counterexample time and run), timing_report.md (the derivations, the
// side-by-side table, the safety figure), gantt.png/.svg (the three computers and the ADC
// around the worst case, gnuplot) and digital.vcd of the focus run.
#pragma once

#include <nlohmann/json.hpp>

#include "skinsim/scheduler/timing_verify.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::scheduler::timing {

nlohmann::json timing_json(const scenario::Scenario& sc, const Verification& v);
std::string timing_report_markdown(const scenario::Scenario& sc, const Verification& v);
// The Gantt chart's gnuplot script (inline data) for the focus window; "" without one.
std::string gantt_script(const Verification& v, const std::string& output_file, bool svg);

// Writes all of the above into `out` (plots skipped when `plots` is false or gnuplot is
// missing; the report says so).
void write_timing_outputs(const scenario::Scenario& sc, const Verification& v,
                          traces::OutputDir& out, bool plots);

}  // namespace skinsim::scheduler::timing
