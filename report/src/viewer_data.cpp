// The viewer's data object from a run folder (viewer_data.h).
#include "skinsim/report/viewer_data.h"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "skinsim/core/error.h"
#include "skinsim/core/interrupt.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/cspace.h"
#include "skinsim/models/world.h"
#include "skinsim/report/obstacle_map.h"
#include "skinsim/report/traced_series.h"
#include "skinsim/report/viewer_pack.h"
#include "skinsim/report/viewer_read.h"
#include "skinsim/traces/gzip.h"
#include "skinsim/traces/json_io.h"
#include "skinsim/traces/signal_trace.h"

namespace skinsim::report {
namespace {

namespace fs = std::filesystem;
namespace tr = skinsim::traces;
using nlohmann::json;

const tr::SignalColumn& column(const tr::SignalTrace& t, const char* name, const fs::path& file) {
  const int i = t.find(name);
  if (i < 0) throw InputError(file.string() + ": no column " + name + " (not a skinsim run?)");
  return t.columns[static_cast<std::size_t>(i)];
}

std::vector<std::int64_t> ints_of(const tr::SignalColumn& c) {
  if (c.type == tr::ColumnType::kInt) return c.ints;
  std::vector<std::int64_t> out;
  out.reserve(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) out.push_back(std::llround(c.number(i)));
  return out;
}

std::vector<double> reals_of(const tr::SignalColumn& c) {
  std::vector<double> out;
  out.reserve(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) out.push_back(c.number(i));
  return out;
}

// Text column -> indices into `names` (shared by signals and planner: one mode table).
std::vector<std::int64_t> indices_of(const tr::SignalColumn& c, std::vector<std::string>& names) {
  std::vector<std::int64_t> out;
  out.reserve(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::string v = c.text(i);
    std::size_t k = 0;
    while (k < names.size() && names[k] != v) ++k;
    if (k == names.size()) names.push_back(v);
    out.push_back(static_cast<std::int64_t>(k));
  }
  return out;
}

json arm_json(const scenario::Scenario& s) {
  const auto& g = s.arm.geometry;
  return {{"l1_m", g.l1_m},
          {"l2_m", g.l2_m},
          {"elbow_tail_m", g.elbow_tail_m},
          {"upper_width_m", g.upper_width_m},
          {"fore_width_m", g.fore_width_m},
          {"theta1_min_deg", g.theta1_min_deg},
          {"theta1_max_deg", g.theta1_max_deg},
          {"theta2_min_deg", g.theta2_min_deg},
          {"theta2_max_deg", g.theta2_max_deg}};
}

json obstacles_json(const models::World& world) {
  json out = json::array();
  for (const auto& part : world.parts()) {
    if (part.is_circle) {
      out.push_back({{"circle", {part.centre_m.x(), part.centre_m.y(), part.radius_m}}});
    } else {
      json pts = json::array();
      for (const auto& p : part.outline) pts.push_back({p.x(), p.y()});
      out.push_back({{"polygon", pts}});
    }
  }
  return out;
}

// Each pair in its link frame: [link, s, lateral, normal x, normal y] (skin_layout.h).
json skin_json(const scenario::Scenario& s) {
  const hardware_models::SkinLayout layout(s.hardware.layout, s.arm.geometry);
  json sites = json::array();
  for (const auto& p : layout.sites())
    sites.push_back({p.link, p.s_m, p.lateral_m, p.normal_link.x(), p.normal_link.y()});
  return {{"modules", layout.modules()},
          {"pairs_per_module", layout.pairs_per_module()},
          {"beam_half_angle_rad", layout.beam_half_angle_rad()},
          {"beam_length_m", units::in_to_m(s.hardware.optics.detection_distance_in)},
          {"adc_bits", s.hardware.adc.bits},
          {"adc_vref_v", s.hardware.adc.vref_v},
          {"sites", sites}};
}

// The true C-space obstacle image at 1 degree over the joint limits, one bit a cell.
json cspace_json(const scenario::Scenario& s) {
  const models::CspaceMap& map = *obstacle_map(s);  // shared with the plots
  std::string bits((static_cast<std::size_t>(map.n1) * map.n2 + 7) / 8, '\0');
  for (int i2 = 0; i2 < map.n2; ++i2)
    for (int i1 = 0; i1 < map.n1; ++i1)
      if (map.collides(i1, i2)) {
        const std::size_t k = map.index(i1, i2);
        bits[k / 8] = static_cast<char>(bits[k / 8] | (1 << (k % 8)));
      }
  return {{"theta1_min_deg", map.grid.theta1_min_deg},
          {"theta2_min_deg", map.grid.theta2_min_deg},
          {"step_deg", map.grid.step_deg},
          {"n1", map.n1},
          {"n2", map.n2},
          {"collides", base64(deflate_zlib(bits))}};
}

// What the page shows of summary.json (not the wall time: the page is the same each run).
json summary_json(const fs::path& file) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return nullptr;
  const json j = tr::read_json_file(file);
  json out;
  for (const char* k : {"result", "min_clearance_m", "path_length_rad", "sim_time_s",
                        "software_version", "trace_sha256", "contact_count", "fidelity"})
    if (j.contains(k)) out[k] = j[k];
  out["legs"] = json::array();
  for (const auto& l : j.value("legs", json::array()))
    out["legs"].push_back({{"result", l.value("result", "")},
                           {"reason", l.value("reason", "")},
                           {"start_s", l.value("start_s", 0.0)},
                           {"end_s", l.value("end_s", 0.0)},
                           {"hits", l.value("hits", 0)},
                           {"leaves", l.value("leaves", 0)}});
  return out;
}

void pack_signals(SeriesPack& pack, const fs::path& file, std::vector<std::string>& modes) {
  const tr::SignalTrace t = tr::read_signal_trace(file);
  pack.add_ints("sig.t", ints_of(column(t, "time_ns", file)), true, 1e-9);
  pack.add_ints("sig.leg", ints_of(column(t, "leg", file)), false);
  pack.add_reals("sig.theta1", reals_of(column(t, "theta1_rad", file)));
  pack.add_reals("sig.theta2", reals_of(column(t, "theta2_rad", file)));
  pack.add_ints("sig.cmd1", ints_of(column(t, "cmd1_count", file)), false);
  pack.add_ints("sig.cmd2", ints_of(column(t, "cmd2_count", file)), false);
  pack.add_reals("sig.clearance", reals_of(column(t, "clearance_m", file)));
  pack.add_ints("sig.mode", indices_of(column(t, "mode", file), modes), false);
}

void pack_planner(SeriesPack& pack, const fs::path& file, std::vector<std::string>& modes) {
  const tr::SignalTrace t = tr::read_signal_trace(file);
  pack.add_ints("plan.t", ints_of(column(t, "time_ns", file)), true, 1e-9);
  pack.add_ints("plan.leg", ints_of(column(t, "leg", file)), false);
  pack.add_ints("plan.mode", indices_of(column(t, "mode", file), modes), false);
  pack.add_reals("plan.theta1", reals_of(column(t, "reported1_rad", file)));
  pack.add_reals("plan.theta2", reals_of(column(t, "reported2_rad", file)));
  pack.add_ints("plan.contacts", ints_of(column(t, "contacts", file)), false);
  pack.add_ints("plan.chosen", ints_of(column(t, "chosen_pair", file)), false);
  pack.add_ints("plan.hit", ints_of(column(t, "hit", file)), false);
  pack.add_ints("plan.leave", ints_of(column(t, "leave", file)), false);
}

// Every ADC sample: time, pair index (module * pairs + pair), code, analog out in uV;
// streamed into the pack (a 600 s run has 2.4 million samples).
void pack_samples(SeriesPack& pack, const fs::path& file, int pairs_per_module) {
  IntSeries t("adc.t", true, 1e-9), pair("adc.pair", true), code("adc.code", true),
      v("adc.v", true, 1e-6), sensing("adc.sensing", false);
  for_each_row(file,
               {{"time_ns"}, {"module"}, {"pair"}, {"code_count"}, {"sampled_V", 1e6}, {"sensing"}},
               [&](const std::vector<std::int64_t>& r) {
                 t.push(r[0]);
                 pair.push(r[1] * pairs_per_module + r[2]);
                 code.push(r[3]);
                 v.push(r[4]);
                 sensing.push(r[5]);
               });
  for (IntSeries* s : {&t, &pair, &code, &v, &sensing}) pack.add(std::move(*s));
}

// Every change of every VCD line, streamed into the pack.
json pack_digital(SeriesPack& pack, const fs::path& file) {
  json lines = json::array();
  std::vector<std::optional<std::pair<IntSeries, IntSeries>>> series;  // by variable
  for_each_vcd_change(
      file,
      [&](const VcdLine& var) {
        // The bus lines; planner and servo have their own lanes from signals.csv.
        if (!var.name.starts_with("senscon.") && !var.name.starts_with("modules.")) {
          series.emplace_back();
          return;
        }
        const std::string id = "dig" + std::to_string(lines.size());
        series.emplace_back(std::in_place, IntSeries(id + ".t", true, 1e-9),
                            IntSeries(id + ".v", true));
        lines.push_back({{"name", var.name}, {"width", var.width}, {"id", id}});
      },
      [&](std::size_t k, std::int64_t t, std::int64_t v) {
        if (!series[k]) return;
        series[k]->first.push(t);
        series[k]->second.push(v);
      });
  for (auto& s : series) {
    if (!s) continue;
    pack.add(std::move(s->first));
    pack.add(std::move(s->second));
  }
  return lines;
}

}  // namespace

json viewer_data(const scenario::Scenario& s, const fs::path& run_dir, TracedSeries* tap) {
  json d = viewer_series(s, run_dir, tap);
  add_viewer_summary(d, run_dir / "summary.json");
  return d;
}

void add_viewer_summary(json& d, const fs::path& summary_file) {
  d["summary"] = summary_json(summary_file);
}

json viewer_series(const scenario::Scenario& s, const fs::path& run_dir, TracedSeries* tap) {
  const models::World world(s.world, s.arm.geometry);
  json d;
  d["format_version"] = 1;
  d["scenario"] = s.name;
  d["description"] = s.description;
  d["arm"] = arm_json(s);
  d["start_deg"] = {s.host.start_theta1_deg, s.host.start_theta2_deg};
  d["targets_deg"] = json::array();
  for (const auto& t : s.host.targets) d["targets_deg"].push_back({t.theta1_deg, t.theta2_deg});
  d["obstacles"] = obstacles_json(world);
  d["skin"] = skin_json(s);
  d["cspace"] = cspace_json(s);
  SeriesPack pack;
  std::vector<std::string> modes;
  pack_signals(pack, run_dir / "signals.csv", modes);
  pack_planner(pack, run_dir / "planner.csv", modes);
  std::error_code ec;
  // Each as written: plain or compressed (traces/gzip.h).
  const auto adc = tr::find_trace(run_dir, "adc_samples.csv");
  d["has_adc"] = adc.has_value();
  throw_if_interrupted();  // each large trace read is a poll point (core/interrupt.h)
  // The run's own records when they read as the files would (traced_series.h).
  if (adc && tap && tap->adc_exact())
    tap->add_samples(pack);
  else if (adc)
    pack_samples(pack, *adc, d["skin"]["pairs_per_module"]);
  throw_if_interrupted();
  const auto vcd = tr::find_trace(run_dir, "digital.vcd");
  if (vcd && tap && tap->vcd_exact())
    d["digital"] = tap->take_digital(pack);
  else
    d["digital"] = vcd ? pack_digital(pack, *vcd) : json::array();
  throw_if_interrupted();
  d["modes"] = modes;
  d["pack"] = pack.finish();
  return d;
}

}  // namespace skinsim::report
