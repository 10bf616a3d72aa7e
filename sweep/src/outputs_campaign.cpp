// Kind "faults": summary.json's "campaign" and campaign.md (see outputs.h).
#include <cstdio>
#include <map>

#include "outputs.h"
#include "worlds_case.h"

namespace skinsim::sweep::detail {
namespace {

bool caught(const std::string& klass) {
  return klass == "analysis" || klass == "monitor" || klass == "verdict";
}

// A table cell: '|' and line breaks would end it.
std::string cell(std::string s) {
  std::string out;
  for (char c : s)
    out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

std::string percent(std::size_t part, std::size_t whole) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f %%", whole ? 100.0 * double(part) / double(whole) : 0.0);
  return buf;
}

}  // namespace

nlohmann::json campaign_tally(const std::vector<CaseRecord>& records) {
  std::map<std::string, std::size_t> by_class;
  std::size_t cases = 0, hits = 0, missed = 0;
  std::string base_class, base_text;
  nlohmann::json not_caught = nlohmann::json::array();
  for (const CaseRecord& r : records) {
    const std::string klass = label_of(r.metrics, "class");
    if (r.c.index == 0) {  // the fault-free base
      base_class = klass;
      base_text = label_of(r.metrics, "cause");
      continue;
    }
    ++cases;
    ++by_class[klass];
    hits += caught(klass);
    missed += klass == "missed";
    if (!caught(klass))
      not_caught.push_back({{"index", r.c.index},
                            {"change", label_of(r.metrics, "change")},
                            {"class", klass},
                            {"text", label_of(r.metrics, "cause")}});
  }
  return {{"cases", cases},
          {"by_class", by_class},
          {"caught", hits},
          {"missed", missed},
          {"caught_fraction", cases ? double(hits) / double(cases) : 0.0},
          {"caught_of_consequential", hits + missed ? double(hits) / double(hits + missed) : 1.0},
          {"base", {{"class", base_class}, {"text", base_text}}},
          {"not_caught", not_caught}};
}

std::string campaign_markdown(const Study& study, const std::vector<CaseRecord>& records) {
  const nlohmann::json t = campaign_tally(records);
  const std::size_t cases = t["cases"], hits = t["caught"], missed = t["missed"];
  std::string out = "Study `" + study.name + "` on `" + study.base_scenario_as_written +
                    "`: " + std::to_string(cases) + " faults and mutations, " +
                    std::to_string(hits) + " caught (" + percent(hits, cases) + "), ";
  const auto& by = t["by_class"];
  auto count = [&](const char* k) { return by.contains(k) ? by[k].get<std::size_t>() : 0; };
  out += std::to_string(count("analysis")) + " by the analysis, " +
         std::to_string(count("monitor")) + " by a monitor, " + std::to_string(count("verdict")) +
         " by the run verdict; " + std::to_string(count("consequence-free")) +
         " consequence-free, " + std::to_string(missed) + " missed (caught of those with a " +
         "consequence: " + percent(hits, hits + missed) +
         "). The fault-free base: " + t["base"]["class"].get<std::string>() + ".\n\n";
  out +=
      "| case | change | class | caught by | cause (caught), evidence (consequence-free), "
      "what changed (missed) |\n|---|---|---|---|---|\n";
  for (const CaseRecord& r : records)
    out += "| " + std::to_string(r.c.index) + " | " + cell(label_of(r.metrics, "change")) + " | " +
           cell(label_of(r.metrics, "class")) + " | " + cell(label_of(r.metrics, "caught_by")) +
           " | " + cell(label_of(r.metrics, "cause")) + " |\n";
  return out;
}

}  // namespace skinsim::sweep::detail
