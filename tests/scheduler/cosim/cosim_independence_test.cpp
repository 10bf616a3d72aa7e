// A run's result depends only on its scenario, not on what ran before it in the process
// (what hidden caches would break): A, then B with other hardware, world and seed, then A
// again give A's traces bit for bit; a compiled model shared by runs, also by concurrent
// ones, gives the traces of a run that compiles its own.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include "skinsim/scenario/load.h"
#include "skinsim/scheduler/compiled_model.h"
#include "skinsim/scheduler/cosim.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/output_dir.h"

namespace skinsim::scheduler {
namespace {

namespace fs = std::filesystem;
namespace hw = hardware_models;

scenario::Scenario paper(const std::string& name, std::vector<std::string> sets) {
  return scenario::load_scenario_or_throw(
      std::string(SKINSIM_SOURCE_DIR) + "/scenarios/paper/" + name + ".yaml", sets);
}

// Runs into a fresh folder and returns the hash of its traces.
std::string run_hash(const scenario::Scenario& s, const fs::path& dir,
                     std::shared_ptr<const CompiledModel> model = nullptr) {
  fs::remove_all(dir);
  traces::OutputDir o(dir);
  run_cosimulation(s, {}, &o, std::move(model));
  o.commit();
  return traces::trace_sha256(dir);
}

TEST(CosimIndependence, RunAfterAnotherScenarioGivesItsOwnTraces) {
  const auto a = paper("rectangle", {"sim.max_time=1.5"});
  // B differs in everything a compile reads: the ray bundle, the receiver (its calibration
  // and envelope tables), the module frequencies, the world and the seed.
  const auto b =
      paper("c-shape", {"sim.max_time=1.5", "sim.seed=7", "hardware.optics.rays_per_beam=97",
                        "hardware.receiver.r3_ohm=5000"});
  const fs::path base = fs::temp_directory_path() / "skinsim_cosim_independence";
  const std::string first = run_hash(a, base / "a1");
  const std::string other = run_hash(b, base / "b");
  const std::string again = run_hash(a, base / "a2");
  EXPECT_EQ(first, again);
  EXPECT_NE(first, other);
  fs::remove_all(base);
}

TEST(CosimIndependence, SharedModelGivesTheTracesOfAnOwnCompile) {
  const auto a = paper("rectangle", {"sim.max_time=1.0"});
  const fs::path base = fs::temp_directory_path() / "skinsim_cosim_shared_model";
  const std::string own = run_hash(a, base / "own");
  const auto model = compile(a, a.sim.fidelity);
  std::string h1, h2;
  std::thread t1([&] { h1 = run_hash(a, base / "t1", model); });
  std::thread t2([&] { h2 = run_hash(a, base / "t2", model); });
  t1.join();
  t2.join();
  EXPECT_EQ(h1, own);
  EXPECT_EQ(h2, own);
  fs::remove_all(base);
}

TEST(CosimIndependence, ModelOfOtherParametersIsRefused) {
  const auto a = paper("rectangle", {"sim.max_time=0.1"});
  auto other = a;
  other.sim.seed = a.sim.seed + 1;
  const auto model = compile(other, a.sim.fidelity);
  EXPECT_THROW(run_cosimulation(a, {}, nullptr, model), std::logic_error);
}

TEST(CosimIndependence, HardwareCacheCompilesOncePerKey) {
  const auto a = paper("rectangle", {});
  auto world = a;  // another world, the same hardware
  world.world.obstacles.pop_back();
  auto seed = a;  // another seed: another ray bundle
  seed.sim.seed = a.sim.seed + 1;
  const hw::Fidelity f = a.sim.fidelity;
  HardwareCache cache;
  const auto ha = cache.get(a, f);
  EXPECT_EQ(cache.get(world, f), ha);
  EXPECT_NE(cache.get(seed, f), ha);
  EXPECT_EQ(compile(world, f, &cache)->hardware, ha);
  EXPECT_NE(compile_key(world, f), compile_key(a, f));
  EXPECT_EQ(hardware_key(world, f), hardware_key(a, f));
  // The arm's geometry places the pairs, whose light ceilings the tables' pulse grids reach.
  auto arm = a;
  arm.arm.geometry.fore_width_m *= 1.1;
  EXPECT_NE(hardware_key(arm, f), hardware_key(a, f));
}

}  // namespace
}  // namespace skinsim::scheduler
