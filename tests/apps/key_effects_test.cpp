// The keys issue 16 part 2 found doing nothing, each probed as the long test probes every
// key (key_effects.h): now they change a run or `skinsim timing`'s exit, or they are
// refused, or gone; and the documentation-only marker reaches show-config.
#include <gtest/gtest.h>

#include <unistd.h>

#include "key_effects.h"

namespace skinsim::apps::test {
namespace {

KeyProbe probe(const std::string& key) {
  const fs::path work =
      fs::temp_directory_path() / ("skinsim-key-effect-" + std::to_string(getpid()));
  fs::create_directories(work);
  for (const KeyCase& c : key_cases())
    if (c.key.path == key) {
      const KeyProbe p = probe_key(c, work);
      fs::remove_all(work);
      return p;
    }
  fs::remove_all(work);
  ADD_FAILURE() << "no key " << key;
  return {};
}

TEST(KeyEffects, TheKeysFoundDeadNowChangeARunOrTheTimingVerdict) {
  for (const char* key : {"hardware.receiver.led_current_a", "expect.timing_pass",
                          "faults[0].module", "controller.planner.velocity_scale_deg_s"}) {
    const KeyProbe p = probe(key);
    EXPECT_EQ(p.effect, KeyEffect::kChanged) << key << ": " << p.detail;
  }
}

TEST(KeyEffects, SensconsPeriodAndDriftAreRefused) {
  for (const char* key : {"computers.senscon.period", "computers.senscon.drift_ppm"}) {
    const KeyProbe p = probe(key);
    EXPECT_EQ(p.effect, KeyEffect::kRefused) << key << ": " << p.detail;
    EXPECT_NE(p.detail.find("expected 0: Senscon"), std::string::npos) << p.detail;
  }
}

TEST(KeyEffects, RemovedKeysAreUnknown) {
  for (const char* set :
       {"arm.servo.command_period_s=0.03", "hardware.receiver.fidelity=circuit"}) {
    const scenario::LoadResult r = scenario::load_defaults({set});
    ASSERT_FALSE(r.ok()) << set;
    EXPECT_NE(r.diagnostics.front().message.find("unknown key"), std::string::npos)
        << scenario::format(r.diagnostics);
  }
}

TEST(KeyEffects, DocumentationOnlyKeysAreMarkedInTheSchemaAndInShowConfig) {
  const scenario::LoadResult r = load_base("motion", {});
  ASSERT_TRUE(r.ok());
  std::set<std::string> marked;
  for (const auto& k : scenario::schema_keys(r.scenario))
    if (k.documentation_only) marked.insert(k.path);
  EXPECT_EQ(marked, (std::set<std::string>{"name", "description", "world.obstacles[0].name",
                                           "arm.dynamics.torque_constant_nm_a"}));
  const std::string yaml = scenario::to_yaml(r.scenario);
  EXPECT_NE(yaml.find("description: \"\"                         # free text (documentation only)"),
            std::string::npos)
      << yaml.substr(0, 200);
  // The marker is on the key it precedes only.
  EXPECT_EQ(yaml.find("l1_m: 0.4318                        # [m] shoulder to elbow (DH a2) ("),
            std::string::npos);
}

}  // namespace
}  // namespace skinsim::apps::test
