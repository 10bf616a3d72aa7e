// Reading a study file: YAML -> Study, every problem a Diagnostic at its position. Swept
// keys and values are checked by loading the base scenario with each one as a --set.
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <tuple>

#include "evaluators.h"
#include "scenario_keys.h"
#include "skinsim/core/error.h"
#include "skinsim/core/input_file.h"
#include "skinsim/scenario/duration.h"
#include "skinsim/scenario/yaml_documents.h"
#include "skinsim/sweep/study.h"
#include "skinsim/worlds/params.h"
#include "suggest.h"
#include "yaml_map.h"

namespace skinsim::sweep {
namespace {

using detail::describe;
using detail::DiagSink;
using detail::MapReader;
using detail::mark_of;
using scenario::Diagnostic;

// Shortest text that reads back to exactly `x`.
std::string number_text(double x) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

std::optional<double> parse_number(const std::string& s) {
  std::string_view v = s;
  if (!v.empty() && v.front() == '+') v.remove_prefix(1);
  double x = 0;
  const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size() || !std::isfinite(x))
    return std::nullopt;
  return x;
}

// The root map of a single-document study, or nullopt after reporting why not.
std::optional<YAML::Node> parse_root(const std::string& text, const DiagSink& sink) {
  try {
    const std::vector<YAML::Mark> starts = scenario::yaml_document_starts(text, 2);
    if (starts.size() >= 2) {
      const YAML::Mark a = starts[0], b = starts[1];
      sink.error(b.pos == a.pos ? a : b, "",
                 b.pos == a.pos ? "malformed YAML" : "expected one YAML document, found several");
      return std::nullopt;
    }
    YAML::Node root = YAML::Load(text);
    if (starts.empty() || root.IsNull()) {
      sink.error(YAML::Mark::null_mark(), "",
                 "empty study: expected a map with 'study' and 'parameters'");
      return std::nullopt;
    }
    if (!root.IsMap()) {
      sink.error(
          root.Mark(), "",
          "expected a map (study, parameters, plots) at the top level, got " + describe(root));
      return std::nullopt;
    }
    return root;
  } catch (const YAML::ParserException& e) {
    sink.error(e.mark, "", "malformed YAML: " + e.msg);
  } catch (const std::exception& e) {
    sink.error(YAML::Mark::null_mark(), "", std::string("malformed YAML: ") + e.what());
  }
  return std::nullopt;
}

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

// Reads the study file, section by section.
class StudyReader {
 public:
  StudyReader(const DiagSink& sink, const std::filesystem::path& base_dir, Study& study)
      : sink_(sink), base_dir_(base_dir), s_(study) {}

  void read(const YAML::Node& root) {
    MapReader top(sink_, root, "", YAML::Mark());
    read_header(top.take("study"), top.mark());
    const YAML::Node worlds = top.take("worlds");
    if (s_.kind == "worlds") {
      read_worlds(worlds, top.mark());
    } else if (worlds.IsDefined()) {
      sink_.error(mark_of(top.key_node("worlds"), top.mark()), "worlds", "only with kind 'worlds'");
    }
    const YAML::Node parameters = top.take("parameters");
    if (s_.kind != "worlds" || parameters.IsDefined()) read_parameters(parameters, top.mark());
    read_plots(top.take("plots"));
    top.finish();
    if (!check_case_count()) return;
    if (!base_ok_) return;
    check_parameters();
    check_plots();
  }

 private:
  // A scalar string, or nullopt after reporting it.
  std::optional<std::string> scalar(const YAML::Node& n, const std::string& path,
                                    const YAML::Mark& fallback) {
    if (n.IsDefined() && n.IsScalar()) return n.Scalar();
    sink_.error(mark_of(n, fallback), path, "expected a string, got " + describe(n));
    return std::nullopt;
  }
  std::optional<std::string> choice(const YAML::Node& n, const std::string& path,
                                    const YAML::Mark& fallback,
                                    const std::vector<std::string>& choices) {
    auto s = scalar(n, path, fallback);
    if (!s) return std::nullopt;
    for (const auto& c : choices)
      if (c == *s) return s;
    std::string message =
        "expected one of " + detail::quoted_list(choices) + ", got " + describe(n);
    const std::string near = detail::closest(*s, choices);
    if (!near.empty()) message += "; did you mean '" + near + "'?";
    sink_.error(mark_of(n, fallback), path, message);
    return std::nullopt;
  }
  std::optional<std::int64_t> integer(const YAML::Node& n, const std::string& path,
                                      const YAML::Mark& fallback, std::int64_t min) {
    std::int64_t x = 0;
    bool ok = false;
    if (n.IsDefined() && n.IsScalar()) {
      std::string_view v = n.Scalar();
      if (!v.empty() && v.front() == '+') v.remove_prefix(1);
      const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
      ok = !v.empty() && r.ec == std::errc() && r.ptr == v.data() + v.size();
    }
    if (!ok || x < min) {
      sink_.error(mark_of(n, fallback), path,
                  "expected an integer >= " + std::to_string(min) + ", got " + describe(n));
      return std::nullopt;
    }
    return x;
  }
  std::optional<double> number(const YAML::Node& n, const std::string& path,
                               const YAML::Mark& fallback) {
    std::optional<double> x;
    if (n.IsDefined() && n.IsScalar()) x = parse_number(n.Scalar());
    if (!x) sink_.error(mark_of(n, fallback), path, "expected a number, got " + describe(n));
    return x;
  }
  void missing(const MapReader& m, const std::string& key) {
    sink_.error(m.mark(), m.path_of(key), "missing required key");
  }

  void read_header(const YAML::Node& node, const YAML::Mark& fallback) {
    if (!node.IsDefined()) {
      sink_.error(fallback, "study", "missing required section");
      return;
    }
    MapReader m(sink_, node, "study", fallback);
    if (!m.is_map()) return;
    if (auto v = m.take("name"); v.IsDefined()) {
      if (auto s = scalar(v, "study.name", m.mark())) s_.name = *s;
    } else {
      missing(m, "name");
    }
    if (auto v = m.take("kind"); v.IsDefined()) {
      if (auto s = choice(v, "study.kind", m.mark(), evaluator_kinds())) s_.kind = *s;
    } else {
      missing(m, "kind");
    }
    if (auto v = m.take("fidelity"); v.IsDefined()) {
      if (auto s = choice(v, "study.fidelity", m.mark(), {"circuit", "envelope"})) s_.fidelity = *s;
    }
    if (auto v = m.take("shuffle"); v.IsDefined()) {
      if (auto s = choice(v, "study.shuffle", m.mark(), {"false", "true"}))
        s_.shuffle = *s == "true";
    }
    if (auto v = m.take("seed"); v.IsDefined()) {
      if (auto x = integer(v, "study.seed", m.mark(), 0)) s_.seed = static_cast<std::uint64_t>(*x);
    }
    if (auto v = m.take("samples"); v.IsDefined()) {
      samples_node_ = v;
      if (auto x = integer(v, "study.samples", m.mark(), 1))
        s_.samples = static_cast<std::size_t>(*x);
    }
    if (auto v = m.take("base_scenario"); v.IsDefined()) {
      if (auto s = scalar(v, "study.base_scenario", m.mark())) load_base(*s, v);
    } else {
      missing(m, "base_scenario");
    }
    header_mark_ = m.mark();
    m.finish();
  }

  // The worlds section of kind "worlds": seed and count required; obstacles (MIN..MAX),
  // first, step_deg and attempts optional (worlds::WorldGenParams defaults).
  void read_worlds(const YAML::Node& node, const YAML::Mark& fallback) {
    if (!node.IsDefined()) {
      sink_.error(fallback, "worlds", "missing required section (kind worlds: {seed, count})");
      return;
    }
    MapReader m(sink_, node, "worlds", fallback);
    if (!m.is_map()) return;
    WorldsSpec w;
    bool ok = true;
    if (auto v = m.take("seed"); v.IsDefined()) {
      auto x = integer(v, "worlds.seed", m.mark(), 0);
      ok = ok && x;
      if (x) w.seed = static_cast<std::uint64_t>(*x);
    } else {
      missing(m, "seed"), ok = false;
    }
    if (auto v = m.take("count"); v.IsDefined()) {
      count_node_ = v;
      auto x = integer(v, "worlds.count", m.mark(), 1);
      ok = ok && x;
      if (x) w.params.count = static_cast<std::size_t>(*x);
    } else {
      missing(m, "count"), ok = false;
    }
    if (auto v = m.take("first"); v.IsDefined()) {
      auto x = integer(v, "worlds.first", m.mark(), 0);
      ok = ok && x;
      if (x) w.params.first = static_cast<std::size_t>(*x);
    }
    if (auto v = m.take("obstacles"); v.IsDefined()) {
      try {
        if (!v.IsScalar()) throw InputError("expected MIN..MAX, got " + describe(v));
        std::tie(w.params.min_obstacles, w.params.max_obstacles) =
            worlds::parse_obstacle_range(v.Scalar());
      } catch (const InputError& e) {
        sink_.error(v.Mark(), "worlds.obstacles", e.what());
        ok = false;
      }
    }
    if (auto v = m.take("step_deg"); v.IsDefined()) {
      auto x = number(v, "worlds.step_deg", m.mark());
      ok = ok && x;
      if (x) w.params.grid_step_deg = *x;
    }
    if (auto v = m.take("attempts"); v.IsDefined()) {
      auto x = integer(v, "worlds.attempts", m.mark(), 1);
      ok = ok && x;
      if (x) w.params.attempts = static_cast<int>(std::min<std::int64_t>(*x, 1 << 30));
    }
    m.finish();
    if (!ok) return;
    try {
      worlds::check_params(w.params);
    } catch (const InputError& e) {
      sink_.error(m.mark(), "worlds", e.what());
      return;
    }
    s_.worlds = w;
  }

  void load_base(const std::string& as_written, const YAML::Node& node) {
    s_.base_scenario_as_written = as_written;
    const std::filesystem::path p(as_written);
    s_.base_scenario = p.is_absolute() ? p : (base_dir_ / p).lexically_normal();
    if (!read_text(s_.base_scenario, s_.base_scenario_text)) {
      sink_.error(node.Mark(), "study.base_scenario",
                  "cannot read the base scenario '" + s_.base_scenario.string() + "'");
      return;
    }
    const auto r =
        scenario::load_scenario_from_string(s_.base_scenario_text, s_.base_scenario.string());
    if (!r.ok()) {
      sink_.error(node.Mark(), "study.base_scenario",
                  "the base scenario '" + s_.base_scenario.string() + "' has errors:");
      sink_.out->insert(sink_.out->end(), r.diagnostics.begin(), r.diagnostics.end());
      return;
    }
    base_ = r.scenario;
    s_.base_scenario_hash = scenario::scenario_hash(base_);
    keys_ = detail::collect_scenario_keys(base_);
    base_ok_ = true;
  }

  // The scenario text of one listed value: a scalar as written, a list in flow style.
  std::optional<std::string> value_text(const YAML::Node& n, const std::string& path,
                                        const YAML::Mark& fallback) {
    if (n.IsDefined() && n.IsScalar()) {
      YAML::Emitter e;
      e << n.Scalar();
      return std::string(e.c_str());
    }
    if (n.IsDefined() && n.IsSequence()) {
      bool flat = true;
      for (const auto& item : n) flat = flat && item.IsScalar();
      if (flat) {
        YAML::Emitter e;
        e << YAML::Flow << n;
        return std::string(e.c_str());
      }
    }
    sink_.error(mark_of(n, fallback), path,
                "expected a value (a scalar, or a flat list for a list key), got " + describe(n));
    return std::nullopt;
  }

  struct ParamNodes {
    YAML::Node key, values, range, steps, random;
    YAML::Mark mark;
    std::vector<YAML::Node> value_nodes;
    std::size_t step_count = 0;  // kRange
  };

  void read_parameters(const YAML::Node& node, const YAML::Mark& fallback) {
    if (!node.IsDefined()) {
      sink_.error(fallback, "parameters", "missing required section");
      return;
    }
    if (!node.IsSequence() || node.size() == 0) {
      sink_.error(mark_of(node, fallback), "parameters",
                  "expected a non-empty list of parameters ({key, values} | {key, range, steps} | "
                  "{key, random}), got " +
                      describe(node));
      return;
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string path = "parameters[" + std::to_string(i) + "]";
      MapReader m(sink_, node[i], path, mark_of(node, fallback));
      Parameter p;
      ParamNodes pn;
      pn.mark = m.mark();
      if (!m.is_map()) {
        params_.push_back(p), nodes_.push_back(pn), valid_.push_back(false);
        continue;
      }
      bool ok = true;
      pn.key = m.take("key");
      pn.values = m.take("values");
      pn.range = m.take("range");
      pn.steps = m.take("steps");
      pn.random = m.take("random");
      if (!pn.key.IsDefined()) {
        missing(m, "key"), ok = false;
      } else if (auto s = scalar(pn.key, path + ".key", m.mark())) {
        p.key = *s;
      } else {
        ok = false;
      }
      const int modes = pn.values.IsDefined() + pn.range.IsDefined() + pn.random.IsDefined();
      if (modes != 1) {
        sink_.error(m.mark(), path,
                    modes == 0 ? "expected one of 'values', 'range' (with 'steps') or 'random'"
                               : "give only one of 'values', 'range' and 'random'");
        ok = false;
      } else if (pn.values.IsDefined()) {
        p.mode = Parameter::Mode::kValues;
        if (!pn.values.IsSequence() || pn.values.size() == 0) {
          sink_.error(mark_of(pn.values, m.mark()), path + ".values",
                      "expected a non-empty list of values, got " + describe(pn.values));
          ok = false;
        } else {
          for (std::size_t j = 0; j < pn.values.size(); ++j) {
            const YAML::Node v = pn.values[j];
            pn.value_nodes.push_back(v);
            auto t = value_text(v, path + ".values[" + std::to_string(j) + "]", m.mark());
            if (t) p.values.push_back(*t);
            ok = ok && t.has_value();
          }
        }
      } else if (pn.range.IsDefined()) {
        p.mode = Parameter::Mode::kRange;
        if (!pn.range.IsSequence() || pn.range.size() != 2) {
          sink_.error(mark_of(pn.range, m.mark()), path + ".range",
                      "expected [lo, hi], got " + describe(pn.range));
          ok = false;
        } else {
          auto lo = number(pn.range[0], path + ".range[0]", m.mark());
          auto hi = number(pn.range[1], path + ".range[1]", m.mark());
          ok = ok && lo && hi;
          if (lo) p.min = *lo;
          if (hi) p.max = *hi;
        }
        if (!pn.steps.IsDefined()) {
          missing(m, "steps"), ok = false;
        } else if (auto n = integer(pn.steps, path + ".steps", m.mark(), 2)) {
          pn.step_count = static_cast<std::size_t>(*n);
        } else {
          ok = false;
        }
      } else {
        p.mode = Parameter::Mode::kRandom;
        MapReader r(sink_, pn.random, path + ".random", m.mark());
        if (r.is_map()) {
          const YAML::Node lo = r.take("min"), hi = r.take("max");
          if (!lo.IsDefined()) missing(r, "min"), ok = false;
          if (!hi.IsDefined()) missing(r, "max"), ok = false;
          const bool have_a = lo.IsDefined() && number(lo, path + ".random.min", r.mark());
          const bool have_b = hi.IsDefined() && number(hi, path + ".random.max", r.mark());
          if (have_a) p.min = parse_number(lo.Scalar()).value_or(0.0);
          if (have_b) p.max = parse_number(hi.Scalar()).value_or(0.0);
          if (have_a && have_b && !(p.min < p.max)) {
            sink_.error(hi.Mark(), path + ".random.max", "must be greater than min");
            ok = false;
          }
          ok = ok && have_a && have_b;
          r.finish();
        } else {
          ok = false;
        }
      }
      if (pn.steps.IsDefined() && !pn.range.IsDefined()) {
        sink_.error(mark_of(m.key_node("steps"), m.mark()), path + ".steps", "only with 'range'");
        ok = false;
      }
      m.finish();
      params_.push_back(p), nodes_.push_back(pn), valid_.push_back(ok);
    }
    parameters_mark_ = mark_of(node, fallback);
  }

  void read_plots(const YAML::Node& node) {
    if (!node.IsDefined()) return;
    if (!node.IsSequence()) {
      sink_.error(node.Mark(), "plots", "expected a list of plots, got " + describe(node));
      return;
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string path = "plots[" + std::to_string(i) + "]";
      MapReader m(sink_, node[i], path, node.Mark());
      if (!m.is_map()) continue;
      Plot p;
      std::vector<YAML::Node> field_nodes(4);
      const YAML::Node type = m.take("type");
      std::optional<std::string> t;
      if (!type.IsDefined())
        missing(m, "type");
      else
        t = choice(type, path + ".type", m.mark(), {"line", "map"});
      if (!t) {
        for (const char* k : {"x", "y", "z", "series"}) m.take(k);
        m.finish();
        continue;
      }
      p.type = *t;
      const std::vector<std::pair<std::string, std::string*>> fields =
          p.type == "line"
              ? std::vector<std::pair<std::string, std::string*>>{{"x", &p.x},
                                                                  {"y", &p.y},
                                                                  {"series", &p.series}}
              : std::vector<std::pair<std::string, std::string*>>{
                    {"x", &p.x}, {"y", &p.y}, {"z", &p.z}};
      std::vector<YAML::Node> nodes;
      for (const auto& [k, dst] : fields) {
        const YAML::Node v = m.take(k);
        nodes.push_back(v);
        if (!v.IsDefined()) {
          if (k != "series") missing(m, k);
          continue;
        }
        if (auto s = scalar(v, path + "." + k, m.mark())) *dst = *s;
      }
      m.finish();
      plots_.push_back(p);
      plot_nodes_.push_back(nodes);
      plot_paths_.push_back(path);
      plot_marks_.push_back(m.mark());
    }
  }

  // The values a range or random parameter takes, as scenario text, or "" if it cannot.
  std::string value_from_number(const Parameter& p, double x, const std::string& path,
                                const YAML::Mark& mark) {
    if (p.type == "number") return number_text(x);
    if (p.type == "integer") {
      if (p.mode == Parameter::Mode::kRandom) return std::to_string(std::llround(x));
      if (std::abs(x - std::round(x)) > 1e-9 * std::max(1.0, std::abs(x))) {
        sink_.error(mark, path,
                    "'" + p.key + "' is an integer key; the range gives " + number_text(x) +
                        " (choose ends and steps that give whole numbers)");
        return "";
      }
      return std::to_string(std::llround(x));
    }
    if (p.type == "duration") {
      const double ns = std::round(x * 1e9);
      if (!(std::abs(ns) < 9e18)) {
        sink_.error(mark, path, "duration out of range: " + number_text(x) + " s");
        return "";
      }
      return scenario::format_duration(SimTime::ns(static_cast<std::int64_t>(ns)));
    }
    sink_.error(mark, path,
                "'" + p.key + "' is a " + p.type +
                    " key; ranges and random samples need a number, integer or duration key");
    return "";
  }

  // Loads the base scenario with one --set; returns its diagnostics.
  std::vector<Diagnostic> try_set(const std::string& key, const std::string& value) {
    return scenario::load_scenario_from_string(s_.base_scenario_text, s_.base_scenario.string(),
                                               {key + "=" + value})
        .diagnostics;
  }
  // Reports the problems of one value at `mark`.
  bool check_value(const std::string& key, const std::string& value, const std::string& path,
                   const YAML::Mark& mark) {
    const auto ds = try_set(key, value);
    for (const Diagnostic& d : ds) sink_.error(mark, path, d.message);
    return ds.empty();
  }

  // Keys each generated world overwrites (worlds::apply_world).
  static bool set_by_world(const std::string& key) {
    for (const char* prefix :
         {"world.obstacles", "host.start_theta", "host.targets", "expect.", "name", "description"})
      if (key.rfind(prefix, 0) == 0) return true;
    return false;
  }

  // The study's cases are at most kMaxStudyCases, checked before any list of values or
  // cases is built: reported at the factor that is largest (worlds.count, a parameter's
  // values or steps, samples), with the product computed in doubles (no overflow).
  bool check_case_count() {
    struct Factor {
      double n;
      YAML::Mark mark;
      std::string path;
    };
    std::vector<Factor> factors;
    if (s_.worlds)
      factors.push_back(
          {double(s_.worlds->params.count), mark_of(count_node_, header_mark_), "worlds.count"});
    for (std::size_t i = 0; i < params_.size(); ++i) {
      const ParamNodes& pn = nodes_[i];
      const std::string path = "parameters[" + std::to_string(i) + "]";
      if (params_[i].mode == Parameter::Mode::kValues)
        factors.push_back(
            {double(params_[i].values.size()), mark_of(pn.values, pn.mark), path + ".values"});
      else if (params_[i].mode == Parameter::Mode::kRange)
        factors.push_back({double(pn.step_count), mark_of(pn.steps, pn.mark), path + ".steps"});
    }
    if (s_.samples > 0)
      factors.push_back(
          {double(s_.samples), mark_of(samples_node_, header_mark_), "study.samples"});
    double total = 1.0;
    const Factor* largest = nullptr;
    for (const Factor& f : factors) {
      total *= std::max(f.n, 1.0);
      if (!largest || f.n > largest->n) largest = &f;
    }
    if (total <= kMaxStudyCases || !largest) return true;
    std::string product;
    for (const Factor& f : factors)
      product += (product.empty() ? "" : " x ") + f.path + " " + number_text(f.n);
    sink_.error(largest->mark, largest->path,
                "expected at most " + number_text(kMaxStudyCases) + " cases in all, got " +
                    number_text(total) + " (" + product + ")");
    return false;
  }

  void check_parameters() {
    std::vector<std::string> all_keys;
    for (const auto& [k, info] : keys_.leaves) all_keys.push_back(k);
    std::set<std::string> seen;
    bool any_random = false;
    for (std::size_t i = 0; i < params_.size(); ++i) {
      Parameter& p = params_[i];
      const ParamNodes& pn = nodes_[i];
      const std::string path = "parameters[" + std::to_string(i) + "]";
      if (!valid_[i]) continue;
      const YAML::Mark key_mark = mark_of(pn.key, pn.mark);
      const auto leaf = keys_.leaves.find(p.key);
      if (leaf == keys_.leaves.end()) {
        bool container = false;
        for (const auto& c : keys_.containers) container = container || c == p.key;
        std::string message;
        if (container) {
          message = "'" + p.key + "' is a section or list of the scenario, not a value";
        } else {
          message = "unknown scenario key '" + p.key + "'";
          const std::string near = detail::closest(p.key, all_keys);
          if (!near.empty()) message += " (did you mean '" + near + "'?)";
        }
        sink_.error(key_mark, path + ".key", message);
        continue;
      }
      if (s_.kind == "worlds" && set_by_world(p.key)) {
        sink_.error(key_mark, path + ".key",
                    "'" + p.key + "' is set by each generated world (kind worlds)");
        continue;
      }
      if (!seen.insert(p.key).second) {
        sink_.error(key_mark, path + ".key", "'" + p.key + "' is swept twice");
        continue;
      }
      p.type = leaf->second.type;
      p.unit = leaf->second.unit;
      bool ok = true;
      if (p.mode == Parameter::Mode::kValues) {
        for (std::size_t j = 0; j < p.values.size(); ++j)
          ok = check_value(p.key, p.values[j], path + ".values[" + std::to_string(j) + "]",
                           mark_of(pn.value_nodes[j], pn.mark)) &&
               ok;
      } else if (p.mode == Parameter::Mode::kRange) {
        const std::size_t n = pn.step_count;
        for (std::size_t j = 0; j < n && ok; ++j) {
          const double x = j + 1 == n ? p.max
                                      : p.min + (p.max - p.min) * static_cast<double>(j) /
                                                    static_cast<double>(n - 1);
          const std::string t =
              value_from_number(p, x, path + ".range", mark_of(pn.range, pn.mark));
          ok = !t.empty() && check_value(p.key, t, path + ".range", mark_of(pn.range, pn.mark));
          if (ok) p.values.push_back(t);
        }
      } else {
        any_random = true;
        const YAML::Mark m = mark_of(pn.random, pn.mark);
        for (double x : {p.min, p.max}) {
          const std::string t = value_from_number(p, x, path + ".random", m);
          ok = ok && !t.empty() && check_value(p.key, t, path + ".random", m);
          if (!ok) break;
        }
      }
      if (ok) s_.parameters.push_back(p);
    }
    if (any_random && s_.samples == 0)
      sink_.error(header_mark_, "study.samples",
                  "missing: random parameters need the number of samples per grid point");
    if (!any_random && s_.samples != 0)
      sink_.error(mark_of(samples_node_, header_mark_), "study.samples",
                  "only with random parameters");
  }

  void check_plots() {
    std::vector<std::string> params;
    for (const auto& p : params_) params.push_back(p.key);
    const std::vector<std::string>* metrics = known_metrics(s_.kind);
    for (std::size_t i = 0; i < plots_.size(); ++i) {
      const Plot& p = plots_[i];
      const auto& nodes = plot_nodes_[i];
      const std::vector<std::pair<std::string, bool>> roles =
          p.type == "line"
              ? std::vector<std::pair<std::string, bool>>{{"x", true},
                                                          {"y", false},
                                                          {"series", true}}
              : std::vector<std::pair<std::string, bool>>{{"x", true}, {"y", true}, {"z", false}};
      const std::vector<std::string> values = {p.x, p.y, p.type == "line" ? p.series : p.z};
      bool ok = true;
      for (std::size_t r = 0; r < roles.size(); ++r) {
        const std::string& v = values[r];
        if (v.empty()) continue;
        const std::string path = plot_paths_[i] + "." + roles[r].first;
        const YAML::Mark mark = mark_of(nodes[r], plot_marks_[i]);
        const bool is_param = roles[r].second;
        if (!is_param && !metrics) continue;  // metrics of this kind known only after the run
        const std::vector<std::string>& names = is_param ? params : *metrics;
        bool found = false;
        for (const auto& n : names) found = found || n == v;
        if (found) continue;
        std::string message =
            (is_param ? "not a swept parameter: '" : "unknown metric '") + v + "'";
        if (!is_param) message += " of kind '" + s_.kind + "'";
        const std::string near = detail::closest(v, names);
        if (!near.empty()) message += "; did you mean '" + near + "'?";
        sink_.error(mark, path, message);
        ok = false;
      }
      if (ok && p.type == "map" && p.x == p.y) {
        sink_.error(plot_marks_[i], plot_paths_[i], "x and y must be different parameters");
        ok = false;
      }
      if (ok) s_.plots.push_back(p);
    }
  }

  DiagSink sink_;
  std::filesystem::path base_dir_;
  Study& s_;
  scenario::Scenario base_;
  detail::ScenarioKeys keys_;
  bool base_ok_ = false;
  YAML::Mark header_mark_, parameters_mark_;
  YAML::Node samples_node_, count_node_;
  std::vector<Parameter> params_;
  std::vector<ParamNodes> nodes_;
  std::vector<bool> valid_;
  std::vector<Plot> plots_;
  std::vector<std::vector<YAML::Node>> plot_nodes_;
  std::vector<std::string> plot_paths_;
  std::vector<YAML::Mark> plot_marks_;
};

// The study file's diagnostics in file order (line, column); the base scenario's own
// diagnostics stay right after the study.base_scenario error that introduces them.
void sort_diagnostics(const std::string& file, std::vector<Diagnostic>& ds) {
  std::vector<Diagnostic> own, base;
  for (auto& d : ds) (d.file == file ? own : base).push_back(std::move(d));
  std::stable_sort(own.begin(), own.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::tie(a.line, a.col) < std::tie(b.line, b.col);
  });
  ds.clear();
  for (auto& d : own) {
    const bool intro = d.key_path == "study.base_scenario" && !base.empty();
    ds.push_back(std::move(d));
    if (intro) {
      ds.insert(ds.end(), base.begin(), base.end());
      base.clear();
    }
  }
  ds.insert(ds.end(), base.begin(), base.end());
}

}  // namespace

StudyLoadResult load_study_from_string(std::string_view text, const std::string& file_name,
                                       const std::filesystem::path& base_dir) {
  StudyLoadResult r;
  r.study.file = file_name;
  r.study.source_text = std::string(text);
  const DiagSink sink{file_name, &r.diagnostics};
  const auto root = parse_root(std::string(text), sink);
  if (!root) return r;
  try {
    StudyReader(sink, base_dir, r.study).read(*root);
  } catch (const std::exception& e) {  // a yaml-cpp surprise is bad input, not a crash
    sink.error(YAML::Mark::null_mark(), "", std::string("cannot read: ") + e.what());
  }
  sort_diagnostics(file_name, r.diagnostics);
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
  if (p.type == "duration") {
    const auto t = scenario::parse_duration(value);
    if (t) out = t->seconds();
    return t.has_value();
  }
  if (p.type == "boolean") {
    if (value == "true" || value == "True" || value == "TRUE") return out = 1.0, true;
    if (value == "false" || value == "False" || value == "FALSE") return out = 0.0, true;
    return false;
  }
  if (p.type == "number" || p.type == "integer") {
    const auto x = parse_number(value);
    if (x) out = *x;
    return x.has_value();
  }
  return false;
}

}  // namespace skinsim::sweep
