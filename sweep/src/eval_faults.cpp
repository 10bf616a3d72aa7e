// Study kind "faults": a fault campaign's case through every check (campaign_check.h) and
// its class against the fault-free run of the base scenario, which is computed once per
// evaluator (a study run) and shared by the cases. A fault that only the circuit receivers
// model is judged at circuit fidelity, against the base at circuit fidelity.
#include <optional>
#include <string>

#include "campaign_check.h"
#include "evaluators.h"
#include "skinsim/core/error.h"
#include "skinsim/scenario/load.h"

namespace skinsim::sweep {
namespace {

// A drifting VCO acts where the receivers have one: its own pulse rate and the light of the
// other modules meeting it (docs/faults.md); the envelope has neither.
bool needs_circuit(const CaseInput& in) {
  return in.change && in.change->fault && !in.scenario.faults.empty() &&
         in.scenario.faults.back().kind == scenario::FaultKind::kVcoDrift &&
         in.scenario.sim.fidelity == hardware_models::Fidelity::kEnvelope;
}

}  // namespace

CaseMetrics evaluate_faults_case(const CaseInput& given, FaultsContext& context) {
  if (!given.baseline) throw std::logic_error("kind faults: the case has no fault-free scenario");
  std::optional<CaseInput> at_circuit;
  if (needs_circuit(given)) {
    at_circuit.emplace(given);
    at_circuit->scenario.sim.fidelity = hardware_models::Fidelity::kCircuit;
    at_circuit->baseline->sim.fidelity = hardware_models::Fidelity::kCircuit;
  }
  const CaseInput& in = at_circuit ? *at_circuit : given;
  const scenario::Scenario& base_sc = *in.baseline;
  const auto base = context.baselines.get(scenario::scenario_hash(base_sc), [&] {
    return detail::check_scenario(base_sc, &context.hardware, "base", in.index, in.stall_timeout_s);
  });
  const bool fault_free = !in.change;
  const std::shared_ptr<const detail::CheckedRun> own =
      fault_free ? base
                 : std::make_shared<const detail::CheckedRun>(detail::check_scenario(
                       in.scenario, &context.hardware, "case", in.index, in.stall_timeout_s));
  const detail::Classification k =
      detail::classify(*own, *base, in.scenario, fault_free, in.change && in.change->fault);
  const std::string change = fault_free ? "none (the base scenario)" : in.change->name;
  const scheduler::CosimResult& r = own->run;
  const double acted = !fault_free && in.change->fault && !r.faults.empty()
                           ? static_cast<double>(r.faults.back().acted)
                           : 0.0;
  int reached = 0;
  for (const auto& leg : r.legs) reached += leg.result == scenario::LegOutcome::kReached;
  CaseMetrics m;
  m.values = {{"min_clearance_m", r.min_clearance_m},
              {"path_deviation_deg", k.path_deviation_deg},
              {"margin_used", k.margin_used},
              {"fault_acted", acted},
              {"legs_reached", static_cast<double>(reached)},
              {"analysis_failures", static_cast<double>(own->analysis.size())},
              {"monitor_failures", static_cast<double>(own->monitors.size())},
              {"verdict_failures", static_cast<double>(own->verdict.size())},
              {"cause_time_s", k.time_s}};
  m.labels = {{"change", change},         {"class", k.klass},
              {"caught_by", k.caught_by}, {"check", k.check},
              {"component", k.component}, {"result", scenario::to_string(r.result)},
              {"cause", k.text}};
  return m;
}

}  // namespace skinsim::sweep
