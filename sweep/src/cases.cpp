// Case enumeration, seeds and hashes (see cases.h).
#include "skinsim/sweep/cases.h"

#include <cmath>

#include "skinsim/core/rng.h"
#include "skinsim/hardware_models/receiver.h"
#include "skinsim/scenario/number_text.h"
#include "skinsim/traces/hash.h"

namespace skinsim::sweep {
namespace {

using scenario::format_number;

std::size_t grid_size(const Study& s) {
  std::size_t n = 1;
  for (const Parameter& p : s.parameters)
    if (p.mode != Parameter::Mode::kRandom) n *= p.values.size();
  return n;
}

// Appends `text` as a length-prefixed field (no separator ambiguity).
void field(std::string& out, const std::string& text) {
  out += std::to_string(text.size()) + ":" + text + ";";
}

// Worlds of a kind "worlds" study (1 for the other kinds).
std::size_t world_count(const Study& s) { return s.worlds ? s.worlds->params.count : 1; }

}  // namespace

std::size_t case_count(const Study& s) {
  if (s.kind == "faults") return 1 + s.campaign.size();
  return world_count(s) * grid_size(s) * (s.samples > 0 ? s.samples : 1);
}

// Kind faults: case 0 is the base scenario with the fixed parameters, case i that with
// campaign entry i - 1.
static std::vector<Case> campaign_cases(const Study& s) {
  const std::string hash = study_hash(s);
  std::vector<Case> cases;
  for (std::size_t i = 0; i <= s.campaign.size(); ++i) {
    Case c;
    c.index = i;
    c.seed = case_seed(s.seed, i);
    for (const Parameter& p : s.parameters) c.sets.emplace_back(p.key, p.values.front());
    if (i > 0) c.sets.emplace_back(s.campaign[i - 1].key, s.campaign[i - 1].value);
    c.id = case_id(hash, c.index, c.sets);
    cases.push_back(std::move(c));
  }
  return cases;
}

std::vector<Case> enumerate_cases(const Study& s) {
  if (s.kind == "faults") return campaign_cases(s);
  const std::size_t grid = grid_size(s), samples = s.samples > 0 ? s.samples : 1;
  const std::string hash = study_hash(s);
  Rng random(s.seed, "sweep.random");
  std::vector<Case> cases;
  cases.reserve(world_count(s) * grid * samples);
  for (std::size_t wg = 0; wg < world_count(s) * grid; ++wg) {
    const std::size_t w = wg / grid, g = wg % grid;  // the world varies slowest
    // Mixed-radix digits of g, the last grid parameter varying fastest.
    std::vector<std::size_t> digit(s.parameters.size(), 0);
    std::size_t rest = g;
    for (std::size_t k = s.parameters.size(); k-- > 0;) {
      const Parameter& p = s.parameters[k];
      if (p.mode == Parameter::Mode::kRandom) continue;
      digit[k] = rest % p.values.size();
      rest /= p.values.size();
    }
    for (std::size_t r = 0; r < samples; ++r) {
      Case c;
      c.index = cases.size();
      c.seed = case_seed(s.seed, c.index);
      for (std::size_t k = 0; k < s.parameters.size(); ++k) {
        const Parameter& p = s.parameters[k];
        c.sets.emplace_back(p.key, p.mode == Parameter::Mode::kRandom
                                       ? parameter_value_text(p, random.uniform(p.min, p.max))
                                       : p.values[digit[k]]);
      }
      if (s.worlds) c.world = s.worlds->params.first + w;
      c.id = case_id(hash, c.index, c.sets, c.world);
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

std::uint64_t case_seed(std::uint64_t study_seed, std::size_t index) {
  return Rng(study_seed, "sweep.case." + std::to_string(index)).next_u64();
}

std::string study_hash(const Study& s) {
  std::string text = "skinsim-study-v1;";
  field(text, s.kind);
  field(text, s.fidelity ? hardware_models::fidelity_name(*s.fidelity) : "");  // "" as before
  if (s.shuffle) field(text, "shuffle");  // absent when off: older studies keep their hash
  field(text, std::to_string(s.seed));
  field(text, std::to_string(s.samples));
  field(text, s.base_scenario_hash);
  for (const Parameter& p : s.parameters) {
    field(text, p.key);
    field(text, std::to_string(static_cast<int>(p.mode)));
    field(text, format_number(p.min));
    field(text, format_number(p.max));
    for (const std::string& v : p.values) field(text, v);
    text += "|";
  }
  if (!s.campaign.empty()) {  // kind "faults" only: its cases
    text += "campaign;";
    for (const CampaignEntry& e : s.campaign) field(text, e.key + "=" + e.value);
  }
  if (s.worlds) {  // only kind "worlds" has the section, so other studies keep their hash
    const worlds::WorldGenParams& w = s.worlds->params;
    text += "worlds;";
    for (const std::string& f :
         {std::to_string(s.worlds->seed), std::to_string(w.count), std::to_string(w.first),
          std::to_string(w.min_obstacles), std::to_string(w.max_obstacles),
          format_number(w.grid_step_deg), std::to_string(w.attempts)})
      field(text, f);
  }
  return traces::sha256_hex(text);
}

std::string case_id(const std::string& study_hash, std::size_t index,
                    const std::vector<std::pair<std::string, std::string>>& sets,
                    std::optional<std::size_t> world) {
  std::string text;
  field(text, study_hash);
  field(text, std::to_string(index));
  for (const auto& [k, v] : sets) field(text, k), field(text, v);
  if (world) field(text, "world=" + std::to_string(*world));
  return traces::sha256_hex(text);
}

std::vector<std::string> set_strings(const std::vector<std::pair<std::string, std::string>>& sets) {
  std::vector<std::string> out;
  for (const auto& [k, v] : sets) out.push_back(k + "=" + v);
  return out;
}

}  // namespace skinsim::sweep
