// `skinsim validate FILE [--set k=v]...`: report every problem of a scenario file as
// FILE:LINE:COL: error: MESSAGE on stderr; exit 2 on any error, 0 (and "FILE: ok") when clean.
// A clean scenario that sets receiver or optics keys is also calibrated as `run` would
// (calibration_check.h).
#include <iostream>
#include <memory>

#include "command.h"
#include "scenario_options.h"
#include "skinsim/simulation/calibration_check.h"

namespace skinsim::apps {
namespace {

int run_validate(const ScenarioOptions& opts) {
  const scenario::LoadResult r = scenario::load_scenario(opts.file, opts.sets);
  for (const scenario::Diagnostic& d : r.diagnostics) std::cerr << scenario::format(d) << "\n";
  if (!r.ok()) return kBadInput;
  if (const auto d = simulation::check_calibration(opts.file, opts.sets, r.scenario)) {
    std::cerr << scenario::format(*d) << "\n";
    return kBadInput;
  }
  std::cout << opts.file << ": ok\n";
  return kOk;
}

void setup_validate(CLI::App& sub, CommandContext& ctx) {
  auto opts = std::make_shared<ScenarioOptions>();
  add_scenario_options(sub, *opts);
  sub.callback([&ctx, opts] { ctx.exit_code = run_validate(*opts); });
}

const bool registered = register_command(
    {"validate", "Check a scenario file; report every problem as FILE:LINE:COL: error: ...",
     &setup_validate});

}  // namespace
}  // namespace skinsim::apps
