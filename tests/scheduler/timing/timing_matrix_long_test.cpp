// The timing matrix (docs/timing.md): the reference, motion and paper scenarios at both
// receiver fidelities, two runs each. No observed value may exceed its analytic bound, for
// every constraint kind and for the safety argument; every constraint but settling passes
// at both fidelities, settling at the envelope fidelity. Slow (circuit co-simulations).
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <ostream>
#include <string>

#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/timing_verify.h"

namespace skinsim::scheduler::timing {
namespace {

namespace hw = skinsim::hardware_models;

struct Cell {
  const char* file;
  hw::Fidelity fidelity;
};

std::string cell_name(const ::testing::TestParamInfo<Cell>& i) {
  std::string n = std::string(i.param.file) + "_" + hw::fidelity_name(i.param.fidelity);
  for (char& ch : n)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return n;
}

// The cell as CTest shows it (not the bytes of the struct).
void PrintTo(const Cell& c, std::ostream* os) {
  *os << c.file << " at " << hw::fidelity_name(c.fidelity);
}

class TimingMatrix : public ::testing::TestWithParam<Cell> {};

TEST_P(TimingMatrix, ObservedWithinEveryBound) {
  const Cell cell = GetParam();
  auto sc =
      scenario::load_scenario_or_throw(std::string(SKINSIM_SOURCE_DIR) + "/scenarios/" + cell.file);
  sc.sim.fidelity = cell.fidelity;
  VerifyOptions o;
  o.runs = 2;
  o.threads = 2;
  // The motion scenario needs 2 s for its sensing onsets; the paper ones have them in 1 s.
  o.sim_time = std::string(cell.file) == "faults/motion.yaml" ? SimTime::s(2) : SimTime::s(1);
  const Verification v = verify_timing(sc, o);
  EXPECT_EQ(v.failed_runs, 0);
  EXPECT_FALSE(v.any_analysis_error);
  for (const auto& c : v.verdicts) {
    const auto& k = c.analysis.constraint;
    std::printf("%s %s %s: bound %.6g, observed %.6g (%lld occurrences)\n", cell.file,
                hw::fidelity_name(cell.fidelity), k.name.c_str(), c.analysis.analytic, c.observed,
                static_cast<long long>(c.occurrences));
    EXPECT_FALSE(c.analysis_error) << k.name;
    if (k.kind == ConstraintKind::kNoOverrun) {
      EXPECT_EQ(c.observed, 0.0) << k.name;  // analytically no overrun
    } else if (c.monitored) {
      EXPECT_LE(c.observed, c.analysis.analytic) << k.name;
    }
    if (k.kind != ConstraintKind::kSettling || cell.fidelity == hw::Fidelity::kEnvelope) {
      EXPECT_TRUE(c.pass) << k.name;
    }
  }
  EXPECT_LE(v.safety.reaction_worst_observed, v.safety.reaction_worst_analytic);
  EXPECT_LE(v.safety.travel_observed_m, v.safety.travel_analytic_m);
  EXPECT_TRUE(v.safety.pass);
  std::printf("%s %s safety: travel %.2f mm analytic, %.2f mm observed, margin %.2f mm\n",
              cell.file, hw::fidelity_name(cell.fidelity), v.safety.travel_analytic_m * 1e3,
              v.safety.travel_observed_m * 1e3, v.safety.margin_m * 1e3);
}

const char* const kFiles[] = {"reference.yaml",           "faults/motion.yaml",
                              "paper/rectangle.yaml",     "paper/unreachable.yaml",
                              "paper/multi-contact.yaml", "paper/c-shape.yaml",
                              "paper/rectangle-kp25.yaml"};

std::vector<Cell> cells() {
  std::vector<Cell> out;
  for (auto f : {hw::Fidelity::kEnvelope, hw::Fidelity::kCircuit})
    for (const char* file : kFiles) out.push_back({file, f});
  return out;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, TimingMatrix, ::testing::ValuesIn(cells()), cell_name);

}  // namespace
}  // namespace skinsim::scheduler::timing
