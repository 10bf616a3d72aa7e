// `skinsim check SCENARIO [--set k=v]... [--json]`: the scenario's consistency checks
// (checks/consistency.h, docs/verification.md): the poll table, the skin's dead zones, the
// modules' VCO rates against the light between them, the ADC's LSB, the planner's assumed
// arm; and the world against the skin: obstacle corners sharper than its rows protect.
// Prints one line per finding (or JSON). Exit status: 0 no finding, 1 findings,
// 2 bad input (FILE:LINE:COL diagnostics).
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "command.h"
#include "scenario_options.h"
#include "skinsim/checks/consistency.h"
#include "skinsim/traces/json_io.h"

namespace skinsim::apps {
namespace {

struct CheckOptions {
  ScenarioOptions scenario;
  bool json = false;
};

nlohmann::json to_json(const scenario::Scenario& s, const std::vector<checks::Finding>& fs) {
  nlohmann::json j;
  j["scenario"] = s.name;
  j["findings"] = nlohmann::json::array();
  for (const auto& f : fs) {
    nlohmann::json v = nlohmann::json::object();
    for (const auto& x : f.values) v[x.name] = {{"value", x.value}, {"unit", x.unit}};
    j["findings"].push_back(
        {{"id", f.id}, {"component", f.component}, {"message", f.message}, {"values", v}});
  }
  j["consistent"] = fs.empty();
  return j;
}

int run_check(const CheckOptions& o) {
  const scenario::Scenario s = load_from_options(o.scenario);
  std::vector<checks::Finding> fs = checks::check_consistency(s);
  const std::vector<checks::Finding> world = checks::check_corners(s);
  fs.insert(fs.end(), world.begin(), world.end());
  if (o.json) {
    std::cout << traces::json_text(to_json(s, fs));
  } else {
    for (const auto& f : fs) std::cout << checks::format(f) << "\n";
    std::cout << s.name << ": "
              << (fs.empty() ? std::string("consistent, no finding")
                             : std::to_string(fs.size()) + " finding" + (fs.size() > 1 ? "s" : ""))
              << "\n";
  }
  return fs.empty() ? kOk : kFailed;
}

void setup_check(CLI::App& sub, CommandContext& ctx) {
  auto opts = std::make_shared<CheckOptions>();
  add_scenario_options(sub, opts->scenario);
  sub.add_flag("--json", opts->json, "JSON instead of text");
  sub.callback([&ctx, opts] { ctx.exit_code = run_check(*opts); });
}

const bool registered = register_command(
    {"check",
     "Consistency checks: poll table, dead zones, VCO rates vs foreign light, ADC LSB, planner's "
     "assumed arm",
     &setup_check});

}  // namespace
}  // namespace skinsim::apps
