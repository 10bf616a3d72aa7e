// Fig. 16-style C-space plot and workspace snapshots of a run, with gnuplot.
#include "skinsim/report/run_plots.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <future>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "skinsim/core/units.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/arm_kinematics.h"
#include "skinsim/models/cspace.h"
#include "skinsim/models/world.h"
#include "skinsim/report/obstacle_map.h"
#include "skinsim/report/traced_series.h"
#include "skinsim/report/viewer_read.h"
#include "skinsim/traces/gnuplot.h"
#include "skinsim/traces/gzip.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/signal_trace.h"

namespace skinsim::report {
namespace {

namespace fs = std::filesystem;
namespace tr = skinsim::traces;
using units::rad_to_deg;

// One colour-blind-safe set for every run plot: viridis stops, and grey for obstacles.
namespace plot_style {
constexpr const char* kObstacle = "#808080";
constexpr const char* kPath = "#3b528b";      // viridis 0.25
constexpr const char* kSnapshot = "#9db4d9";  // kPath, lightened
constexpr const char* kFollow = "#21918c";    // viridis 0.5
constexpr const char* kHit = "#440154";       // viridis 0
constexpr const char* kLeave = "#5ec962";     // viridis 0.75
constexpr const char* kStart = "#000000";
constexpr const char* kTarget = "#e6a100";  // viridis 1.0, darkened to show on white
}  // namespace plot_style

// The scripts of run_plot_scripts, in its order.
constexpr std::array<const char*, 2> kPlotScriptNames{"cspace_path.gp", "workspace.gp"};
// The C-space plot's SVG, drawn by a gnuplot of its own beside its PNG (cairo's PNG is the
// longest of the drawings): this script is removed after; cspace_path.gp keeps both images.
constexpr const char* kCspaceSvgScriptName = "cspace_path_svg.gp";

// The C-space plot's script without its terminal, and the one script for both images.
struct CspaceScript {
  std::string body;
  std::string png() const {
    return tr::gnuplot_terminal(tr::PlotFormat::kPng, 900, 1000, "cspace_path.png") + body;
  }
  std::string svg_terminal() const {
    return tr::gnuplot_terminal(tr::PlotFormat::kSvg, 900, 1000, "cspace_path.svg");
  }
  std::string svg() const { return svg_terminal() + body; }
  std::string both() const { return png() + svg_terminal() + "replot\n"; }
};

// Column `name` of `t`, or an error naming the file.
const tr::SignalColumn& column(const tr::SignalTrace& t, const char* name, const char* file) {
  const int i = t.find(name);
  if (i < 0) throw InputError(std::string(file) + ": no column " + name);
  return t.columns[static_cast<std::size_t>(i)];
}

// The true C-space obstacle image over the joint limits, as gnuplot image rows.
std::vector<std::vector<double>> obstacle_image(const scenario::Scenario& s) {
  const models::CspaceMap& map = *obstacle_map(s);  // shared with the viewer
  std::vector<std::vector<double>> rows;
  for (int i2 = 0; i2 < map.n2; ++i2)
    for (int i1 = 0; i1 < map.n1; ++i1)
      rows.push_back({map.theta1_deg(i1), map.theta2_deg(i2), map.collides(i1, i2) ? 1.0 : 0.0});
  return rows;
}

// One plot element: a data file, its style and its legend title ("" = notitle).
struct Layer {
  std::string file, style, title;
};

// "plot a, \\\n  b, ..." of the layers.
std::string plot_command(const std::vector<Layer>& layers) {
  std::string out = "plot ";
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const Layer& l = layers[i];
    if (i) out += ", \\\n  ";
    out += l.file.empty() ? l.style : tr::gnuplot_quote(l.file) + " " + l.style;
    out += l.title.empty() ? " notitle" : " title " + tr::gnuplot_quote(l.title);
  }
  return out + "\n";
}

// Writes rows to `file` and adds it as a layer, only when there are rows.
void add_layer(std::vector<Layer>& layers, const fs::path& dir, const std::string& file,
               const std::vector<std::string>& columns,
               const std::vector<std::vector<double>>& rows, std::string style, std::string title) {
  if (rows.empty()) return;
  tr::write_gnuplot_data(dir / file, columns, rows);
  layers.push_back({file, std::move(style), std::move(title)});
}

// "rectangle: unreachable (leave point not found ...)" for a title.
std::string verdict_text(const RunVerdict& v) {
  if (v.result.empty()) return "";
  return v.result + (v.cause.empty() ? "" : " (" + v.cause + ")");
}

// The configuration-space plot (Fig. 16).
CspaceScript cspace_script(const scenario::Scenario& s, const fs::path& dir,
                           const tr::SignalTrace& sig, const tr::SignalTrace& plan,
                           const RunVerdict& v) {
  const auto& t1 = column(sig, "theta1_rad", "signals.csv");
  const auto& t2 = column(sig, "theta2_rad", "signals.csv");
  const auto& mode = column(sig, "mode", "signals.csv");
  std::vector<std::vector<double>> path, follow;
  for (std::size_t i = 0; i < sig.rows(); ++i) {
    const std::vector<double> p{rad_to_deg(t1.number(i)), rad_to_deg(t2.number(i))};
    path.push_back(p);
    if (mode.text(i) == "follow") follow.push_back(p);
  }
  std::vector<std::vector<double>> hits, leaves;
  const auto& hit = column(plan, "hit", "planner.csv");
  const auto& leave = column(plan, "leave", "planner.csv");
  const auto& r1 = column(plan, "reported1_rad", "planner.csv");
  const auto& r2 = column(plan, "reported2_rad", "planner.csv");
  for (std::size_t i = 0; i < plan.rows(); ++i) {
    const std::vector<double> p{rad_to_deg(r1.number(i)), rad_to_deg(r2.number(i))};
    if (hit.number(i) != 0) hits.push_back(p);
    if (leave.number(i) != 0) leaves.push_back(p);
  }
  const std::vector<std::vector<double>> start{{s.host.start_theta1_deg, s.host.start_theta2_deg}};
  std::vector<std::vector<double>> targets;
  std::string labels;
  for (std::size_t k = 0; k < s.host.targets.size(); ++k) {
    const auto& t = s.host.targets[k];
    targets.push_back({t.theta1_deg, t.theta2_deg});
    labels += "set label " + tr::gnuplot_quote("T" + std::to_string(k + 1)) + " at " +
              tr::format_double(t.theta1_deg) + "," + tr::format_double(t.theta2_deg) +
              " offset 1.2,1.2 front\n";
  }
  labels += "set label 'S' at " + tr::format_double(s.host.start_theta1_deg) + "," +
            tr::format_double(s.host.start_theta2_deg) + " offset 1.2,1.2 front\n";
  tr::write_gnuplot_data(dir / "plot_obstacles.dat", {"theta1_deg", "theta2_deg", "obstacle"},
                         obstacle_image(s));
  std::vector<Layer> layers{
      {"plot_obstacles.dat", "using 1:2:3 with image", ""},
      {"", "keyentry with boxes fs solid 1.0 fc rgb '" + std::string(plot_style::kObstacle) + "'",
       "true C-space obstacle"}};
  using namespace plot_style;
  add_layer(layers, dir, "plot_path.dat", {"theta1_deg", "theta2_deg"}, path,
            "using 1:2 with lines lw 1.5 lc rgb '" + std::string(kPath) + "'", "path");
  add_layer(layers, dir, "plot_follow.dat", {"theta1_deg", "theta2_deg"}, follow,
            "using 1:2 with points pt 7 ps 0.4 lc rgb '" + std::string(kFollow) + "'",
            "contour following");
  add_layer(layers, dir, "plot_hits.dat", {"theta1_deg", "theta2_deg"}, hits,
            "using 1:2 with points pt 9 ps 1.8 lc rgb '" + std::string(kHit) + "'", "hit H");
  add_layer(layers, dir, "plot_leaves.dat", {"theta1_deg", "theta2_deg"}, leaves,
            "using 1:2 with points pt 13 ps 1.8 lc rgb '" + std::string(kLeave) + "'", "leave L");
  add_layer(layers, dir, "plot_start.dat", {"theta1_deg", "theta2_deg"}, start,
            "using 1:2 with points pt 5 ps 1.6 lc rgb '" + std::string(kStart) + "'", "start S");
  add_layer(layers, dir, "plot_targets.dat", {"theta1_deg", "theta2_deg"}, targets,
            "using 1:2 with points pt 6 ps 2.2 lw 2 lc rgb '" + std::string(kTarget) + "'",
            targets.size() == 1 ? "target T" : "targets T1-T" + std::to_string(targets.size()));
  const auto& g = s.arm.geometry;
  auto num = [](double x) { return tr::format_double(x); };
  std::string body;
  const std::string verdict = verdict_text(v);
  body += "set title " + tr::gnuplot_quote("Configuration space: " + s.name) +
          (verdict.empty() ? "" : ".\"\\n\"." + tr::gnuplot_quote("verdict: " + verdict)) +
          " noenhanced\n";
  body += "set xlabel 'Theta 1 (deg)'\nset ylabel 'Theta 2 (deg)'\nset size ratio -1\n";
  body += "set xrange [" + num(g.theta1_min_deg) + ":" + num(g.theta1_max_deg) + "]\n";
  body += "set yrange [" + num(g.theta2_min_deg) + ":" + num(g.theta2_max_deg) + "]\n";
  body += "set palette defined (0 'white', 1 '" + std::string(kObstacle) +
          "')\nset cbrange [0:1]\nunset colorbox\n";
  body += "set key outside below horizontal noenhanced\nset grid front lc rgb '#cccccc'\n";
  body += labels + plot_command(layers);
  return {body};
}

// Appends the outline of a link box as a closed polygon (then a blank separator row).
void add_box(std::vector<std::vector<double>>& rows, const models::LinkBox& b) {
  const Eigen::Vector2d n(-b.axis.y(), b.axis.x());
  const Eigen::Vector2d a = b.start + n * b.width_m / 2, c = b.start - n * b.width_m / 2;
  const Eigen::Vector2d e = b.start + b.axis * b.length_m;
  const Eigen::Vector2d pts[5] = {a, e + n * b.width_m / 2, e - n * b.width_m / 2, c, a};
  for (const auto& p : pts) rows.push_back({p.x(), p.y()});
  rows.push_back({});
}

// The pairs each module had lit at each of the times `at_ns` (ascending): for each time the
// last sample of each module at or before it, (module, pair, sensing). One pass over the
// samples (the run's own records, or adc_samples.csv or .gz streamed, four columns),
// nothing kept but the last pair per module.
using LitPairs = std::vector<std::vector<std::array<int, 3>>>;
LitPairs lit_pairs(const fs::path& adc, const TracedSeries* tap,
                   const std::vector<std::int64_t>& at_ns) {
  LitPairs out(at_ns.size());
  std::map<int, std::array<int, 3>> last;  // by module: ordered
  std::size_t k = 0;
  const auto close_until = [&](std::int64_t t) {
    for (; k < at_ns.size() && at_ns[k] < t; ++k)
      for (const auto& [m, p] : last) out[k].push_back(p);
  };
  const auto sample = [&](std::int64_t t, int m, int pair, int sensing) {
    close_until(t);
    last[m] = {m, pair, sensing};
  };
  if (tap && tap->lit_pairs_exact()) {
    tap->for_each_sample(sample);
  } else {
    for_each_row(adc, {{"time_ns"}, {"module"}, {"pair"}, {"sensing"}},
                 [&](const std::vector<std::int64_t>& r) {
                   sample(r[0], static_cast<int>(r[1]), static_cast<int>(r[2]),
                          static_cast<int>(r[3]));
                 });
  }
  close_until(std::numeric_limits<std::int64_t>::max());
  return out;
}

// Workspace snapshots: the arm at evenly spaced instants over the obstacles, each with its
// time, the pair each module had lit and its beam; the target poses as ghosts.
std::string workspace_script(const scenario::Scenario& s, const fs::path& dir,
                             const tr::SignalTrace& sig, const std::optional<fs::path>& adc,
                             const TracedSeries* tap) {
  using namespace plot_style;
  const models::World world(s.world, s.arm.geometry);
  const models::ArmKinematics& kin = world.kinematics();
  const hardware_models::SkinLayout layout(s.hardware.layout, s.arm.geometry);
  const double beam_m = units::in_to_m(5.0);  // the detection range (docs/optics.md)
  std::vector<std::vector<double>> obstacles, arms, last, ghosts, sites, beams_on, beams_off;
  for (const auto& part : world.parts()) {
    if (part.is_circle) {
      for (int k = 0; k <= 72; ++k) {
        const double a = 2 * units::kPi * k / 72;
        obstacles.push_back({part.centre_m.x() + part.radius_m * std::cos(a),
                             part.centre_m.y() + part.radius_m * std::sin(a)});
      }
    } else {
      for (const auto& p : part.outline) obstacles.push_back({p.x(), p.y()});
      if (!part.outline.empty())
        obstacles.push_back({part.outline.front().x(), part.outline.front().y()});
    }
    obstacles.push_back({});
  }
  for (const auto& t : s.host.targets) {
    const models::JointAngles q{units::deg_to_rad(t.theta1_deg), units::deg_to_rad(t.theta2_deg)};
    add_box(ghosts, kin.upper_arm(q));
    add_box(ghosts, kin.forearm(q));
  }
  const auto& time = column(sig, "time_ns", "signals.csv");
  const auto& t1 = column(sig, "theta1_rad", "signals.csv");
  const auto& t2 = column(sig, "theta2_rad", "signals.csv");
  const std::size_t n = sig.rows(), snaps = std::min<std::size_t>(12, sig.rows());
  const auto row_of = [&](std::size_t k) { return snaps == 1 ? 0 : k * (n - 1) / (snaps - 1); };
  std::vector<std::int64_t> snap_ns;
  for (std::size_t k = 0; k < snaps; ++k) snap_ns.push_back(time.ints[row_of(k)]);
  const LitPairs lit = adc ? lit_pairs(*adc, tap, snap_ns) : LitPairs(snaps);
  std::string labels;
  for (std::size_t k = 0; k < snaps; ++k) {
    const std::size_t i = row_of(k);
    const models::JointAngles q{t1.number(i), t2.number(i)};
    add_box(k + 1 == snaps ? last : arms, kin.upper_arm(q));
    add_box(k + 1 == snaps ? last : arms, kin.forearm(q));
    const Eigen::Vector2d w = kin.wrist(q);
    char text[48];
    std::snprintf(text, sizeof text, "%zu: %.1f s", k + 1,
                  static_cast<double>(time.ints[i]) * 1e-9);
    labels += "set label " + tr::gnuplot_quote(text) + " at " + tr::format_double(w.x()) + "," +
              tr::format_double(w.y()) + " offset 0.6,0.6 font ',8' tc rgb '" + std::string(kPath) +
              "' front\n";
    const auto frames = hardware_models::SkinLayout::frames(kin, q);
    for (const auto& [m, p, sensing] : lit[k]) {
      if (m < 0 || m >= layout.modules() || p < 0 || p >= layout.pairs_per_module()) continue;
      const auto pose = layout.pose(frames, m * layout.pairs_per_module() + p);
      const Eigen::Vector3d a = pose.site.position, b = a + pose.site.normal * beam_m;
      sites.push_back({a.x(), a.y()});
      auto& beams = sensing ? beams_on : beams_off;
      beams.push_back({a.x(), a.y()});
      beams.push_back({b.x(), b.y()});
      beams.push_back({});
    }
  }
  std::vector<Layer> layers;
  add_layer(layers, dir, "plot_ws_obstacles.dat", {"x_m", "y_m"}, obstacles,
            "using 1:2 with filledcurves closed fc rgb '" + std::string(kObstacle) + "'",
            "obstacles");
  add_layer(layers, dir, "plot_ws_targets.dat", {"x_m", "y_m"}, ghosts,
            "using 1:2 with lines dt 2 lw 1.5 lc rgb '" + std::string(kTarget) + "'",
            "target pose");
  add_layer(layers, dir, "plot_ws_arms.dat", {"x_m", "y_m"}, arms,
            "using 1:2 with lines lc rgb '" + std::string(kSnapshot) + "'",
            "arm (snapshots, numbered: time)");
  add_layer(layers, dir, "plot_ws_last.dat", {"x_m", "y_m"}, last,
            "using 1:2 with lines lw 2 lc rgb '" + std::string(kPath) + "'", "arm (end)");
  add_layer(layers, dir, "plot_ws_beams_on.dat", {"x_m", "y_m"}, beams_on,
            "using 1:2 with lines lw 1.5 lc rgb '" + std::string(kHit) + "'",
            "beam of a lit pair, sensing");
  add_layer(layers, dir, "plot_ws_beams_off.dat", {"x_m", "y_m"}, beams_off,
            "using 1:2 with lines dt 3 lc rgb '" + std::string(kFollow) + "'",
            "beam of a lit pair, nothing in range");
  add_layer(layers, dir, "plot_ws_sites.dat", {"x_m", "y_m"}, sites,
            "using 1:2 with points pt 7 ps 0.5 lc rgb '" + std::string(kStart) + "'",
            "lit pair site");
  std::string script = tr::gnuplot_terminal(tr::PlotFormat::kPng, 900, 800, "workspace.png");
  script += "set title " + tr::gnuplot_quote("Workspace snapshots: " + s.name) + " noenhanced\n";
  script += "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\nset grid\n";
  script += "set xrange [-1:1]\nset yrange [-0.6:1.1]\nset key outside below horizontal\n";
  script += labels + plot_command(layers);
  return script;
}

}  // namespace

namespace {
// The plots' data files written into `dir`, and their scripts.
struct Scripts {
  CspaceScript cspace;
  std::string workspace;
};
Scripts make_scripts(const scenario::Scenario& s, const fs::path& dir, const RunVerdict& v,
                     const TracedSeries* tap) {
  const tr::SignalTrace sig = tr::read_signal_trace(dir / "signals.csv");
  const tr::SignalTrace plan = tr::read_signal_trace(dir / "planner.csv");
  const auto adc = tr::find_trace(dir, "adc_samples.csv");  // plain or .gz
  CspaceScript cspace = cspace_script(s, dir, sig, plan, v);
  return {std::move(cspace), workspace_script(s, dir, sig, adc, tap)};
}
}  // namespace

std::vector<PlotScript> run_plot_scripts(const scenario::Scenario& s, const fs::path& dir,
                                         const RunVerdict& v, const TracedSeries* tap) {
  const Scripts scripts = make_scripts(s, dir, v, tap);
  return {{kPlotScriptNames[0], scripts.cspace.both()}, {kPlotScriptNames[1], scripts.workspace}};
}

struct RunPlotters::Processes {
  std::vector<std::unique_ptr<tr::GnuplotProcess>> list;
};

RunPlotters::RunPlotters(const fs::path& dir) : processes_(std::make_unique<Processes>()) {
  for (const char* name : {kPlotScriptNames[0], kCspaceSvgScriptName, kPlotScriptNames[1]})
    processes_->list.push_back(std::make_unique<tr::GnuplotProcess>(dir, name));
}

RunPlotters::~RunPlotters() = default;

void RunPlotters::run(const fs::path& dir, const std::string& name, const std::string& script) {
  for (auto& p : processes_->list)
    if (p && p->script_name() == name) {
      p->run(script);
      return;
    }
  tr::run_gnuplot(dir, name, script);
}

void write_run_plots(const scenario::Scenario& s, const fs::path& dir, const RunVerdict& v,
                     const TracedSeries* tap, RunPlotters* plotters) {
  const Scripts scripts = make_scripts(s, dir, v, tap);
  const auto draw = [&dir, plotters](const std::string& name, const std::string& text) {
    if (plotters)
      plotters->run(dir, name, text);
    else
      tr::run_gnuplot(dir, name, text);
  };
  // Each gnuplot is a process of its own: all at once (the first error is thrown). The
  // C-space PNG and SVG apart; cspace_path.gp is then the one script that draws both.
  std::vector<std::future<void>> runs;
  runs.push_back(std::async(std::launch::async, [&] {
    draw(kPlotScriptNames[0], scripts.cspace.png());
    tr::write_file_atomic(dir / kPlotScriptNames[0], scripts.cspace.both());
  }));
  runs.push_back(std::async(std::launch::async, [&] {
    draw(kCspaceSvgScriptName, scripts.cspace.svg());
    fs::remove(dir / kCspaceSvgScriptName);
  }));
  runs.push_back(
      std::async(std::launch::async, [&] { draw(kPlotScriptNames[1], scripts.workspace); }));
  for (auto& r : runs) r.wait();
  for (auto& r : runs) r.get();
}

}  // namespace skinsim::report
