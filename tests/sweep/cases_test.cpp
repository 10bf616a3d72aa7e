// Case enumeration against brute force: grids as nested loops in file order, random
// samples from the one documented stream, seeds from (study seed, index) only.
#include <gtest/gtest.h>

#include <functional>
#include <set>

#include "skinsim/core/rng.h"
#include "skinsim/sweep/cases.h"

namespace skinsim::sweep {
namespace {

Parameter grid(const std::string& key, std::vector<std::string> values) {
  Parameter p;
  p.key = key;
  p.mode = Parameter::Mode::kValues;
  p.values = std::move(values);
  p.type = "number";
  return p;
}

Parameter random(const std::string& key, double lo, double hi) {
  Parameter p;
  p.key = key;
  p.mode = Parameter::Mode::kRandom;
  p.min = lo;
  p.max = hi;
  p.type = "number";
  return p;
}

TEST(Cases, GridIsTheCartesianProductInFileOrderFirstSlowest) {
  Study s;
  s.kind = "selftest";
  s.parameters = {grid("a", {"1", "2"}), grid("b", {"x", "y", "z"}), grid("c", {"7", "8"})};
  const auto cases = enumerate_cases(s);
  ASSERT_EQ(cases.size(), 12u);
  EXPECT_EQ(case_count(s), 12u);
  std::size_t i = 0;
  for (const auto& a : s.parameters[0].values)
    for (const auto& b : s.parameters[1].values)
      for (const auto& c : s.parameters[2].values) {
        const std::vector<std::pair<std::string, std::string>> want = {
            {"a", a}, {"b", b}, {"c", c}};
        EXPECT_EQ(cases[i].index, i);
        EXPECT_EQ(cases[i].sets, want) << "case " << i;
        ++i;
      }
}

TEST(Cases, RandomParametersDrawFromOneSeededStreamPerGridPoint) {
  Study s;
  s.kind = "selftest";
  s.seed = 99;
  s.samples = 4;
  s.parameters = {random("r", -1.0, 3.0), grid("g", {"10", "20"}), random("q", 0.0, 0.5)};
  const auto cases = enumerate_cases(s);
  ASSERT_EQ(cases.size(), 8u);
  Rng rng(99, "sweep.random");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(cases[i].sets[1].second, i < 4 ? "10" : "20");
    const double r = rng.uniform(-1.0, 3.0), q = rng.uniform(0.0, 0.5);
    EXPECT_EQ(std::stod(cases[i].sets[0].second), r) << i;  // shortest round-trip text
    EXPECT_EQ(std::stod(cases[i].sets[2].second), q) << i;
  }
  // Deterministic: the same study gives the same cases; another seed other values.
  EXPECT_EQ(enumerate_cases(s)[5].sets, cases[5].sets);
  s.seed = 100;
  EXPECT_NE(enumerate_cases(s)[5].sets, cases[5].sets);
}

TEST(Cases, SeedsDependOnStudySeedAndIndexOnly) {
  Study a;
  a.seed = 7;
  a.parameters = {grid("a", {"1", "2", "3"})};
  Study b = a;
  b.parameters = {grid("other", {"9", "8", "7"}), grid("more", {"1", "2"})};
  const auto ca = enumerate_cases(a), cb = enumerate_cases(b);
  std::set<std::uint64_t> seen;
  for (std::size_t i = 0; i < ca.size(); ++i) {
    EXPECT_EQ(ca[i].seed, cb[i].seed);
    EXPECT_EQ(ca[i].seed, case_seed(7, i));
    seen.insert(ca[i].seed);
  }
  EXPECT_EQ(seen.size(), ca.size());
  EXPECT_NE(case_seed(7, 0), case_seed(8, 0));
}

TEST(Cases, IdsAndHashesChangeWithWhatDeterminesResults) {
  Study s;
  s.kind = "selftest";
  s.base_scenario_hash = "abc";
  s.parameters = {grid("a", {"1", "2"})};
  const std::string h = study_hash(s);
  const auto cases = enumerate_cases(s);
  EXPECT_NE(cases[0].id, cases[1].id);
  EXPECT_EQ(cases[0].id, case_id(h, 0, cases[0].sets));
  Study t = s;
  t.name = "renamed";
  t.plots.push_back(Plot{"line", "a", "sum", "", ""});
  EXPECT_EQ(study_hash(t), h);  // name and plots do not change the cases
  for (auto change : std::vector<std::function<void(Study&)>>{
           [](Study& x) { x.seed = 1; },
           [](Study& x) { x.fidelity = hardware_models::Fidelity::kCircuit; },
           [](Study& x) { x.base_scenario_hash = "abd"; }, [](Study& x) { x.kind = "run"; },
           [](Study& x) { x.shuffle = true; }, [](Study& x) { x.parameters[0].values[1] = "3"; }}) {
    Study u = s;
    change(u);
    EXPECT_NE(study_hash(u), h);
  }
}

}  // namespace
}  // namespace skinsim::sweep
