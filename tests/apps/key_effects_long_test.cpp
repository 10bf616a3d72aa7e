// Every scenario key changes a run or a command's output, or is refused, or is marked
// documentation only (issue 16 part 2; key_effects.h says how each key is probed). About
// 300 keys, each a 1 s co-simulation or two on 2 threads; SKINSIM_KEY_EFFECTS=TEXT probes
// only the keys whose path contains TEXT.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <iostream>
#include <map>
#include <thread>

#include "key_effects.h"

namespace skinsim::apps::test {
namespace {

// The keys marked documentation only: labels, a datum of the spec no model reads, and the
// parts of a timing task the analysis takes from elsewhere (keys_*.cpp say why).
bool documentation_expected(const std::string& key) {
  for (const char* k :
       {"name", "description", "world.obstacles[*].name", "arm.dynamics.torque_constant_nm_a",
        "timing.tasks[*].trigger", "timing.tasks[*].reads"})
    if (key_matches(k, key)) return true;
  return false;
}

// "hardware.modules[3].phase0" -> "hardware.modules[*].phase0".
std::string field_of(const std::string& key) {
  std::string out;
  for (std::size_t i = 0; i < key.size(); ++i) {
    if (key[i] == '[') {
      const std::size_t close = key.find(']', i);
      out += "[*]";
      i = close;
      continue;
    }
    out += key[i];
  }
  return out;
}

TEST(KeyEffects, EveryKeyChangesARunOrACommandOrIsRefused) {
  std::vector<KeyCase> cases = key_cases();
  ASSERT_GT(cases.size(), 250u);
  if (const char* only = std::getenv("SKINSIM_KEY_EFFECTS")) {
    std::vector<KeyCase> kept;
    for (const auto& c : cases)
      if (c.key.path.find(only) != std::string::npos) kept.push_back(c);
    cases = kept;
  }
  const fs::path work =
      fs::temp_directory_path() / ("skinsim-key-effects-" + std::to_string(getpid()));
  std::vector<KeyProbe> probes(cases.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&](int id) {
    const fs::path dir = work / std::to_string(id);
    fs::create_directories(dir);
    for (std::size_t i = next++; i < cases.size(); i = next++) probes[i] = probe_key(cases[i], dir);
  };
  std::thread other(worker, 1);
  worker(0);
  other.join();
  fs::remove_all(work);
  int changed = 0, refused = 0, documentation = 0;
  // A key of list elements (a task's period, a module's phase) is live when it changes
  // something for one element at least: a loop task has no period, module 4 may see nothing.
  std::map<std::string, std::vector<const KeyProbe*>> fields;
  for (const KeyProbe& p : probes) {
    std::cout << key_effect_name(p.effect) << "  " << p.key << " [" << p.base << "] " << p.value
              << (p.observer.empty() ? "" : " -> " + p.observer)
              << (p.detail.empty() ? "" : "  (" + p.detail + ")") << "\n";
    changed += p.effect == KeyEffect::kChanged;
    refused += p.effect == KeyEffect::kRefused;
    documentation += p.effect == KeyEffect::kDocumentationOnly;
    fields[field_of(p.key)].push_back(&p);
    if (p.effect == KeyEffect::kDocumentationOnly) {
      EXPECT_TRUE(documentation_expected(p.key)) << p.key;
    }
  }
  for (const auto& [field, ps] : fields) {
    bool live = false, dead = false;
    std::string why;
    for (const KeyProbe* p : ps) {
      live = live || p->effect == KeyEffect::kChanged;
      dead = dead || p->effect == KeyEffect::kUnchanged;
      if (p->effect == KeyEffect::kUnchanged) why += p->key + ": " + p->detail + "\n";
    }
    EXPECT_FALSE(dead && !live) << field << " changes nothing and is not refused:\n" << why;
  }
  std::cout << probes.size() << " keys: " << changed << " changed, " << refused << " refused, "
            << documentation << " documentation only\n";
}

}  // namespace
}  // namespace skinsim::apps::test
