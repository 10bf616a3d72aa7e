// Case records as JSON files (see case_store.h).
#include "case_store.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "skinsim/traces/atomic_file.h"
#include "skinsim/traces/hash.h"
#include "skinsim/traces/json_io.h"

namespace skinsim::sweep::detail {
namespace {

nlohmann::json number_json(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

std::optional<double> number_from(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (j == "nan") return std::nan("");
  if (j == "inf") return HUGE_VAL;
  if (j == "-inf") return -HUGE_VAL;
  return std::nullopt;
}

}  // namespace

std::string record_text(const CaseRecord& r) {
  nlohmann::json j;
  j["format"] = "skinsim-case-v1";
  j["index"] = r.c.index;
  j["id"] = r.c.id;
  j["seed"] = r.c.seed;
  j["sets"] = nlohmann::json::array();
  for (const auto& [k, v] : r.c.sets) j["sets"].push_back({k, v});
  j["values"] = nlohmann::json::array();
  for (const auto& [k, v] : r.metrics.values) j["values"].push_back({k, number_json(v)});
  j["labels"] = nlohmann::json::array();
  for (const auto& [k, v] : r.metrics.labels) j["labels"].push_back({k, v});
  // Written only when present, so the case files of the other kinds keep their bytes.
  if (r.c.world) j["world"] = *r.c.world;
  if (!r.metrics.series.empty()) {
    j["series"] = nlohmann::json::array();
    for (const auto& [k, v] : r.metrics.series) j["series"].push_back({k, v});
  }
  // The checksum of the text without it: an edited or foreign file fails parse_record.
  j["sha256"] = traces::sha256_hex(traces::json_text(j));
  return traces::json_text(j);
}

std::optional<CaseRecord> parse_record(const std::string& text) {
  try {
    nlohmann::json j = nlohmann::json::parse(text);
    if (j.at("format") != "skinsim-case-v1") return std::nullopt;
    const std::string sum = j.at("sha256").get<std::string>();
    j.erase("sha256");
    if (traces::sha256_hex(traces::json_text(j)) != sum) return std::nullopt;
    CaseRecord r;
    r.c.index = j.at("index").get<std::size_t>();
    r.c.id = j.at("id").get<std::string>();
    r.c.seed = j.at("seed").get<std::uint64_t>();
    for (const auto& s : j.at("sets"))
      r.c.sets.emplace_back(s.at(0).get<std::string>(), s.at(1).get<std::string>());
    for (const auto& v : j.at("values")) {
      const auto x = number_from(v.at(1));
      if (!x) return std::nullopt;
      r.metrics.values.emplace_back(v.at(0).get<std::string>(), *x);
    }
    for (const auto& l : j.at("labels"))
      r.metrics.labels.emplace_back(l.at(0).get<std::string>(), l.at(1).get<std::string>());
    if (j.contains("world")) r.c.world = j.at("world").get<std::size_t>();
    if (j.contains("series"))
      for (const auto& v : j.at("series"))
        r.metrics.series.emplace_back(v.at(0).get<std::string>(),
                                      v.at(1).get<std::vector<double>>());
    return r;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::filesystem::path case_file(const std::filesystem::path& dir, std::size_t index) {
  return dir / "cases" / (std::to_string(index) + ".json");
}

void write_record(const std::filesystem::path& dir, const CaseRecord& r) {
  traces::write_file_atomic(case_file(dir, r.c.index), record_text(r));
}

}  // namespace skinsim::sweep::detail
