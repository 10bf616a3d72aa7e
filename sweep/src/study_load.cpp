// Reading a study file: the scenario loader's visitor reads its sections (study_keys.cpp),
// then the checks that need the base scenario: each swept key and value is checked by
// loading the base scenario with it as a --set, the loader's message placed at the value.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "campaign_text.h"
#include "evaluators.h"
#include "skinsim/core/error.h"
#include "skinsim/core/input_file.h"
#include "skinsim/scenario/duration.h"
#include "skinsim/scenario/number_text.h"
#include "skinsim/scenario/schema.h"
#include "skinsim/scenario/suggest.h"
#include "skinsim/scenario/yaml_file.h"
#include "skinsim/sweep/study.h"
#include "study_file.h"

namespace skinsim::sweep {
namespace {

using scenario::closest;
using scenario::Diagnostic;
using scenario::format_number;
using scenario::ParamVisitor;

const scenario::YamlFileKind kStudyFile{
    "empty study: expected a map with 'study' and 'parameters'",
    "expected a map (study, parameters, plots) at the top level"};

// Reads the whole file; false if it cannot.
bool read_text(const std::filesystem::path& file, std::string& out) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return false;
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return static_cast<bool>(in) || out.empty();
}

// Whether reading already reported a problem at `path` or inside it.
bool reported(const std::vector<Diagnostic>& ds, const std::string& path) {
  for (const Diagnostic& d : ds) {
    const std::string& k = d.key_path;
    if (k.rfind(path, 0) == 0 &&
        (k.size() == path.size() || k[path.size()] == '.' || k[path.size()] == '['))
      return true;
  }
  return false;
}

// Keys each generated world overwrites (worlds::apply_world).
bool set_by_world(const std::string& key) {
  for (const char* prefix :
       {"world.obstacles", "host.start_theta", "host.targets", "expect.", "name", "description"})
    if (key.rfind(prefix, 0) == 0) return true;
  return false;
}

// The checks of a read study file and what they make of it: `v.error(path, ...)` reports
// at the study file's position of `path`.
class StudyChecker {
 public:
  StudyChecker(ParamVisitor& v, const std::vector<Diagnostic>& read,
               const std::filesystem::path& base_dir, Study& study,
               std::vector<Diagnostic>& base_diagnostics)
      : v_(v), read_(read), base_dir_(base_dir), s_(study), base_diagnostics_(base_diagnostics) {}

  void check(detail::StudyFile& f) {
    const detail::HeaderFile& h = f.study;
    s_.name = h.name;
    s_.kind = h.kind;
    s_.fidelity = h.fidelity;
    // The envelope model is a settled-output table driven by one pulse photocurrent: it has
    // no second pulse train, so it cannot represent two frequencies beating.
    if (s_.kind == "interference" && s_.fidelity == hardware_models::Fidelity::kEnvelope)
      v_.error("study.fidelity",
               "kind 'interference' needs fidelity circuit: the envelope model has no foreign "
               "pulse train and cannot represent the beat between two modules' frequencies "
               "(docs/interference.md)");
    s_.shuffle = h.shuffle;
    s_.seed = h.seed;
    s_.samples = h.samples;
    if (!h.base_scenario.empty() && !reported(read_, "study.base_scenario"))
      load_base(h.base_scenario);
    check_worlds(f);
    check_campaign_forms(f);
    if ((s_.kind != "worlds" && s_.kind != "faults") || f.has_parameters) check_parameter_forms(f);
    check_plot_forms(f);
    if (!check_case_count(f) || !base_ok_) return;
    check_parameters(f);
    check_campaign(f);
    check_plots(f);
  }

 private:
  void load_base(const std::string& as_written) {
    s_.base_scenario_as_written = as_written;
    const std::filesystem::path p(as_written);
    s_.base_scenario = p.is_absolute() ? p : (base_dir_ / p).lexically_normal();
    if (!read_text(s_.base_scenario, s_.base_scenario_text)) {
      v_.error("study.base_scenario",
               "cannot read the base scenario '" + s_.base_scenario.string() + "'");
      return;
    }
    const auto r =
        scenario::load_scenario_from_string(s_.base_scenario_text, s_.base_scenario.string());
    if (!r.ok()) {
      v_.error("study.base_scenario",
               "the base scenario '" + s_.base_scenario.string() + "' has errors:");
      base_diagnostics_ = r.diagnostics;
      return;
    }
    s_.base_scenario_hash = scenario::scenario_hash(r.scenario);
    for (scenario::SchemaKey& k : scenario::schema_keys(r.scenario)) {
      std::string path = k.path;
      leaves_.emplace(std::move(path), std::move(k));
    }
    sections_ = scenario::schema_sections(r.scenario);
    base_faults_ = r.scenario.faults;
    targets_ = {r.scenario.hardware.layout.modules, r.scenario.hardware.layout.pairs_per_module,
                r.scenario.hardware.adc.bits};
    base_ok_ = true;
  }

  // Kind faults takes faults: and mutations: (at least one case) and no parameters; the
  // other kinds take neither.
  void check_campaign_forms(const detail::StudyFile& f) {
    if (s_.kind != "faults") {
      if (f.has_faults) v_.error("faults", "only with kind 'faults'");
      if (f.has_mutations) v_.error("mutations", "only with kind 'faults'");
      if (f.has_random_faults) v_.error("random_faults", "only with kind 'faults'");
      return;
    }
    if (f.faults.empty() && f.mutations.empty() && !f.has_random_faults &&
        !reported(read_, "faults") && !reported(read_, "mutations"))
      v_.error(f.has_faults ? "faults" : "study.kind",
               "kind 'faults' needs a non-empty faults: or mutations: list");
  }

  // Each fault and mutation, loaded into the base scenario as the case's --set: its
  // problems at its entry. A fault joins the base's own faults.
  void check_campaign(const detail::StudyFile& f) {
    if (s_.kind != "faults") return;
    // Parameters are fixed overrides of the base, the fault-free case included.
    for (std::size_t i = 0; i < f.parameters.size(); ++i)
      if (!f.parameters[i].has_values || f.parameters[i].values.size() != 1)
        v_.error("parameters[" + std::to_string(i) + "]",
                 "kind 'faults' takes fixed overrides only ({key, values: [one value]}): its "
                 "cases are the faults: and mutations: entries");
    std::string base_list;
    for (const auto& b : base_faults_) base_list += detail::fault_yaml(b) + ", ";
    for (std::size_t i = 0; i < f.faults.size(); ++i) {
      const std::string path = "faults[" + std::to_string(i) + "]";
      if (reported(read_, path)) continue;
      CampaignEntry e{detail::fault_name(f.faults[i]), "faults",
                      "[" + base_list + detail::fault_yaml(f.faults[i]) + "]", true};
      if (check_value(e.key, e.value, path)) s_.campaign.push_back(std::move(e));
    }
    if (f.has_random_faults && !reported(read_, "random_faults")) {
      const auto drawn = detail::random_faults(f.random_faults, targets_);
      for (std::size_t i = 0; i < drawn.size(); ++i) {
        CampaignEntry e{"random " + std::to_string(i) + ": " + detail::fault_name(drawn[i]),
                        "faults", "[" + base_list + detail::fault_yaml(drawn[i]) + "]", true};
        if (check_value(e.key, e.value, "random_faults")) s_.campaign.push_back(std::move(e));
      }
    }
    std::set<std::string> seen;
    for (std::size_t i = 0; i < f.mutations.size(); ++i) {
      const std::string path = "mutations[" + std::to_string(i) + "]";
      const std::string& m = f.mutations[i];
      const auto eq = m.find('=');
      const std::string key = eq == std::string::npos ? "" : m.substr(0, eq);
      if (eq == std::string::npos || key.empty()) {
        v_.error(path, "expected KEY=VALUE (as --set takes it), got '" + m + "'");
        continue;
      }
      // A value, or a whole section or list (a --set replaces it: "faults=[...]").
      if (!leaves_.count(key) &&
          std::find(sections_.begin(), sections_.end(), key) == sections_.end()) {
        std::vector<std::string> all;
        for (const auto& [k, info] : leaves_) all.push_back(k);
        std::string message = "unknown scenario key '" + key + "'";
        const std::string near = closest(key, all);
        if (!near.empty()) message += " (did you mean '" + near + "'?)";
        v_.error(path, message);
        continue;
      }
      if (!seen.insert(m).second) {
        v_.error(path, "'" + m + "' is given twice");
        continue;
      }
      CampaignEntry e{m, key, m.substr(eq + 1), false};
      if (check_value(e.key, e.value, path)) s_.campaign.push_back(std::move(e));
    }
  }

  void check_worlds(const detail::StudyFile& f) {
    if (s_.kind != "worlds") {
      if (f.has_worlds) v_.error("worlds", "only with kind 'worlds'");
      return;
    }
    if (!f.has_worlds) {
      v_.error("worlds", "missing required section (kind worlds: {seed, count})");
      return;
    }
    WorldsSpec w{f.worlds.seed, f.worlds.params};
    try {
      if (!f.worlds.obstacles.empty())
        std::tie(w.params.min_obstacles, w.params.max_obstacles) =
            worlds::parse_obstacle_range(f.worlds.obstacles);
    } catch (const InputError& e) {
      v_.error("worlds.obstacles", e.what());
      return;
    }
    if (reported(read_, "worlds")) return;
    try {
      worlds::check_params(w.params);
    } catch (const InputError& e) {
      v_.error("worlds", e.what());
      return;
    }
    s_.worlds = w;
  }

  // Each parameter's own form (one mode, steps with range only, min < max), before any key
  // is looked up; valid_[i] tells which parameters the later checks take.
  void check_parameter_forms(const detail::StudyFile& f) {
    if (!f.has_parameters) {
      v_.error("parameters", "missing required section");
      return;
    }
    if (reported(read_, "parameters") && f.parameters.empty()) return;
    if (f.parameters.empty()) {
      v_.error("parameters",
               "expected a non-empty list of parameters ({key, values} | {key, range, steps} | "
               "{key, random}), got a list");
      return;
    }
    for (std::size_t i = 0; i < f.parameters.size(); ++i) {
      const detail::ParameterFile& p = f.parameters[i];
      const std::string path = "parameters[" + std::to_string(i) + "]";
      bool ok = !reported(read_, path);
      const int modes = p.has_values + p.has_range + p.has_random;
      if (modes != 1) {
        v_.error(path, modes == 0 ? "expected one of 'values', 'range' (with 'steps') or 'random'"
                                  : "give only one of 'values', 'range' and 'random'");
        ok = false;
      } else if (p.has_range && !p.has_steps) {
        v_.error(path + ".steps", "missing required key");
        ok = false;
      } else if (p.has_random && ok && !(p.min < p.max)) {
        v_.error(path + ".random.max", "must be greater than min");
        ok = false;
      }
      if (p.has_steps && !p.has_range) {
        v_.error(path + ".steps", "only with 'range'");
        ok = false;
      }
      valid_.push_back(ok);
    }
  }

  void check_plot_forms(const detail::StudyFile& f) {
    for (std::size_t i = 0; i < f.plots.size(); ++i) {
      const detail::PlotFile& p = f.plots[i];
      const std::string path = "plots[" + std::to_string(i) + "]";
      bool ok = !reported(read_, path);
      if (ok && p.type == "line" && !p.z.empty()) v_.error(path + ".z", "only with type map");
      if (ok && p.type == "map" && !p.series.empty())
        v_.error(path + ".series", "only with type line");
      plot_valid_.push_back(ok && (p.type == "line" ? p.z.empty() : p.series.empty()));
    }
  }

  // The study's cases are at most kMaxStudyCases, checked before any list of values or
  // cases is built: reported at the factor that is largest (worlds.count, a parameter's
  // values or steps, samples), with the product computed in doubles (no overflow).
  bool check_case_count(const detail::StudyFile& f) {
    std::vector<std::pair<double, std::string>> factors;
    if (s_.worlds) factors.emplace_back(double(s_.worlds->params.count), "worlds.count");
    if (s_.kind == "faults")  // the fault-free case, then one per entry
      factors.emplace_back(double(1 + f.faults.size() + f.mutations.size() +
                                  (f.has_random_faults ? f.random_faults.count : 0)),
                           f.faults.size() >= f.mutations.size() ? "faults" : "mutations");
    for (std::size_t i = 0; i < f.parameters.size(); ++i) {
      const detail::ParameterFile& p = f.parameters[i];
      const std::string path = "parameters[" + std::to_string(i) + "]";
      if (p.has_values)
        factors.emplace_back(double(p.values.size()), path + ".values");
      else if (p.has_range)
        factors.emplace_back(double(p.steps), path + ".steps");
    }
    if (s_.samples > 0) factors.emplace_back(double(s_.samples), "study.samples");
    double total = 1.0;
    const std::pair<double, std::string>* largest = nullptr;
    for (const auto& factor : factors) {
      total *= std::max(factor.first, 1.0);
      if (!largest || factor.first > largest->first) largest = &factor;
    }
    if (total <= kMaxStudyCases || !largest) return true;
    std::string product;
    for (const auto& [n, path] : factors)
      product += (product.empty() ? "" : " x ") + path + " " + format_number(n);
    v_.error(largest->second, "expected at most " + format_number(kMaxStudyCases) +
                                  " cases in all, got " + format_number(total) + " (" + product +
                                  ")");
    return false;
  }

  // The scenario text of a range or random value `x` of `p`, or "" after reporting why not.
  std::string value_from_number(const Parameter& p, double x, const std::string& path) {
    if (p.type == "integer" && p.mode == Parameter::Mode::kRange &&
        std::abs(x - std::round(x)) > 1e-9 * std::max(1.0, std::abs(x))) {
      v_.error(path, "'" + p.key + "' is an integer key; the range gives " + format_number(x) +
                         " (choose ends and steps that give whole numbers)");
      return "";
    }
    if (p.type == "duration" && !(std::abs(std::round(x * 1e9)) < 9e18)) {
      v_.error(path, "duration out of range: " + format_number(x) + " s");
      return "";
    }
    if (p.type == "number" || p.type == "integer" || p.type == "duration")
      return parameter_value_text(p, x);
    v_.error(path, "'" + p.key + "' is a " + p.type +
                       " key; ranges and random samples need a number, integer or duration key");
    return "";
  }

  // Loads the base scenario with `key=value`; reports its problems at `path`.
  bool check_value(const std::string& key, const std::string& value, const std::string& path) {
    const auto ds = scenario::load_scenario_from_string(
                        s_.base_scenario_text, s_.base_scenario.string(), {key + "=" + value})
                        .diagnostics;
    for (const Diagnostic& d : ds) v_.error(path, d.message);
    return ds.empty();
  }

  // The key of parameter `i` names a value of the base scenario that the study may sweep.
  bool check_key(const detail::StudyFile& f, std::size_t i, std::set<std::string>& seen) {
    const std::string& key = f.parameters[i].key;
    const std::string path = "parameters[" + std::to_string(i) + "].key";
    if (!leaves_.count(key)) {
      std::string message;
      if (std::find(sections_.begin(), sections_.end(), key) != sections_.end()) {
        message = "'" + key + "' is a section or list of the scenario, not a value";
      } else {
        std::vector<std::string> all;
        for (const auto& [k, info] : leaves_) all.push_back(k);
        message = "unknown scenario key '" + key + "'";
        const std::string near = closest(key, all);
        if (!near.empty()) message += " (did you mean '" + near + "'?)";
      }
      v_.error(path, message);
      return false;
    }
    if (s_.kind == "worlds" && set_by_world(key)) {
      v_.error(path, "'" + key + "' is set by each generated world (kind worlds)");
      return false;
    }
    if (!seen.insert(key).second) {
      v_.error(path, "'" + key + "' is swept twice");
      return false;
    }
    return true;
  }

  void check_parameters(const detail::StudyFile& f) {
    std::set<std::string> seen;
    bool any_random = false;
    for (std::size_t i = 0; i < f.parameters.size() && i < valid_.size(); ++i) {
      if (!valid_[i] || !check_key(f, i, seen)) continue;
      const detail::ParameterFile& pf = f.parameters[i];
      const std::string path = "parameters[" + std::to_string(i) + "]";
      Parameter p;
      p.key = pf.key;
      p.type = leaves_.at(p.key).type;
      p.unit = leaves_.at(p.key).unit;
      bool ok = true;
      if (pf.has_values) {
        p.mode = Parameter::Mode::kValues;
        p.values = pf.values;
        for (std::size_t j = 0; j < p.values.size(); ++j)
          ok = check_value(p.key, p.values[j], path + ".values[" + std::to_string(j) + "]") && ok;
      } else if (pf.has_range) {
        p.mode = Parameter::Mode::kRange;
        p.min = pf.range[0];
        p.max = pf.range[1];
        const std::size_t n = static_cast<std::size_t>(pf.steps);
        for (std::size_t j = 0; j < n && ok; ++j) {
          const double x = j + 1 == n ? p.max
                                      : p.min + (p.max - p.min) * static_cast<double>(j) /
                                                    static_cast<double>(n - 1);
          const std::string t = value_from_number(p, x, path + ".range");
          ok = !t.empty() && check_value(p.key, t, path + ".range");
          if (ok) p.values.push_back(t);
        }
      } else {
        p.mode = Parameter::Mode::kRandom;
        p.min = pf.min;
        p.max = pf.max;
        any_random = true;
        for (double x : {p.min, p.max}) {
          const std::string t = value_from_number(p, x, path + ".random");
          ok = ok && !t.empty() && check_value(p.key, t, path + ".random");
          if (!ok) break;
        }
      }
      if (ok) s_.parameters.push_back(p);
    }
    if (any_random && s_.samples == 0)
      v_.error("study.samples",
               "missing: random parameters need the number of samples per grid "
               "point");
    if (!any_random && s_.samples != 0) v_.error("study.samples", "only with random parameters");
  }

  void check_plots(const detail::StudyFile& f) {
    std::vector<std::string> params;
    for (const auto& p : f.parameters) params.push_back(p.key);
    const std::vector<std::string>* metrics = known_metrics(s_.kind);
    for (std::size_t i = 0; i < f.plots.size(); ++i) {
      if (!plot_valid_[i]) continue;
      const detail::PlotFile& pf = f.plots[i];
      const bool line = pf.type == "line";
      // (key, value, is a parameter): the roles of the plot's type.
      const std::vector<std::tuple<std::string, std::string, bool>> roles =
          line
              ? std::vector<std::tuple<std::string, std::string, bool>>{{"x", pf.x, true},
                                                                        {"y", pf.y, false},
                                                                        {"series", pf.series, true}}
              : std::vector<std::tuple<std::string, std::string, bool>>{
                    {"x", pf.x, true}, {"y", pf.y, true}, {"z", pf.z, false}};
      const std::string path = "plots[" + std::to_string(i) + "]";
      bool ok = true;
      for (const auto& [role, value, is_param] : roles) {
        if (value.empty()) continue;
        if (!is_param && !metrics) continue;  // metrics of this kind known only after the run
        const std::vector<std::string>& names = is_param ? params : *metrics;
        if (std::find(names.begin(), names.end(), value) != names.end()) continue;
        std::string message =
            (is_param ? "not a swept parameter: '" : "unknown metric '") + value + "'";
        if (!is_param) message += " of kind '" + s_.kind + "'";
        const std::string near = closest(value, names);
        if (!near.empty()) message += "; did you mean '" + near + "'?";
        v_.error(path + "." + role, message);
        ok = false;
      }
      if (ok && !line && pf.x == pf.y) {
        v_.error(path, "x and y must be different parameters");
        ok = false;
      }
      if (ok) s_.plots.push_back(Plot{pf.type, pf.x, pf.y, pf.z, pf.series});
    }
  }

  ParamVisitor& v_;
  const std::vector<Diagnostic>& read_;
  std::filesystem::path base_dir_;
  Study& s_;
  std::vector<Diagnostic>& base_diagnostics_;
  std::map<std::string, scenario::SchemaKey> leaves_;  // the base scenario's keys
  std::vector<std::string> sections_;
  scenario::FaultList base_faults_;
  detail::FaultTargets targets_;
  bool base_ok_ = false;
  std::vector<bool> valid_, plot_valid_;
};

}  // namespace

std::string parameter_value_text(const Parameter& p, double x) {
  if (p.type == "integer") return std::to_string(std::llround(x));
  if (p.type == "duration")
    return scenario::format_duration(SimTime::ns(static_cast<std::int64_t>(std::round(x * 1e9))));
  return format_number(x);
}

StudyLoadResult load_study_from_string(std::string_view text, const std::string& file_name,
                                       const std::filesystem::path& base_dir) {
  StudyLoadResult r;
  r.study.file = file_name;
  r.study.source_text = std::string(text);
  detail::StudyFile file;
  std::vector<Diagnostic> base;
  r.diagnostics = scenario::read_yaml_file(
      text, file_name, kStudyFile, [&](ParamVisitor& v) { detail::visit(v, file); },
      [&](ParamVisitor& v, const std::vector<Diagnostic>& read) {
        StudyChecker(v, read, base_dir, r.study, base).check(file);
      });
  // The base scenario's own diagnostics right after the error that introduces them.
  const auto intro =
      std::find_if(r.diagnostics.begin(), r.diagnostics.end(),
                   [](const Diagnostic& d) { return d.key_path == "study.base_scenario"; });
  r.diagnostics.insert(intro == r.diagnostics.end() ? intro : intro + 1, base.begin(), base.end());
  return r;
}

StudyLoadResult load_study(const std::filesystem::path& file) {
  std::string text;
  if (!read_text(file, text)) {
    StudyLoadResult r;
    r.study.file = file.string();
    const std::string kind = non_regular_input(file);  // a fifo is refused before opening
    r.diagnostics.push_back(
        Diagnostic{file.string(), 0, 0, "",
                   "cannot read the study file" +
                       (kind.empty() ? "" : ": it is " + kind + ", not a regular file")});
    return r;
  }
  return load_study_from_string(text, file.string(), file.parent_path());
}

Study load_study_or_throw(const std::filesystem::path& file) {
  StudyLoadResult r = load_study(file);
  if (!r.ok()) throw InputError(scenario::format(r.diagnostics));
  return std::move(r.study);
}

bool numeric_value(const Parameter& p, const std::string& value, double& out) {
  std::optional<double> x;
  if (p.type == "duration") {
    if (const auto t = scenario::parse_duration(value)) x = t->seconds();
  } else if (p.type == "boolean") {
    if (const auto b = scenario::parse_boolean(value)) x = *b ? 1.0 : 0.0;
  } else if (p.type == "number" || p.type == "integer") {
    x = scenario::parse_number(value);
  }
  if (x) out = *x;
  return x.has_value();
}

}  // namespace skinsim::sweep
