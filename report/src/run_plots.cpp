// Fig. 16-style C-space plot and workspace snapshots of a run, with gnuplot.
#include "skinsim/report/run_plots.h"

#include <cmath>
#include <string>
#include <vector>

#include "skinsim/core/units.h"
#include "skinsim/hardware_models/skin_layout.h"
#include "skinsim/models/arm_kinematics.h"
#include "skinsim/models/cspace.h"
#include "skinsim/models/world.h"
#include "skinsim/traces/gnuplot.h"
#include "skinsim/traces/number_format.h"
#include "skinsim/traces/signal_trace.h"

namespace skinsim::report {
namespace {

namespace fs = std::filesystem;
namespace tr = skinsim::traces;
using units::rad_to_deg;

// Column `name` of `t`, or an error naming the file.
const tr::SignalColumn& column(const tr::SignalTrace& t, const char* name, const char* file) {
  const int i = t.find(name);
  if (i < 0) throw InputError(std::string(file) + ": no column " + name);
  return t.columns[static_cast<std::size_t>(i)];
}

// The true C-space obstacle image over the joint limits, as gnuplot image rows.
std::vector<std::vector<double>> obstacle_image(const scenario::Scenario& s) {
  const models::World world(s.world, s.arm.geometry);
  const models::CspaceMap map =
      models::compute_cspace(world, models::joint_range_grid(s.arm.geometry, 1.0), 2);
  std::vector<std::vector<double>> rows;
  for (int i2 = 0; i2 < map.n2; ++i2)
    for (int i1 = 0; i1 < map.n1; ++i1)
      rows.push_back({map.theta1_deg(i1), map.theta2_deg(i2), map.collides(i1, i2) ? 1.0 : 0.0});
  return rows;
}

// The configuration-space plot (Fig. 16).
void cspace_plot(const scenario::Scenario& s, const fs::path& dir, const tr::SignalTrace& sig,
                 const tr::SignalTrace& plan) {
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
  std::vector<std::vector<double>> targets{{s.host.start_theta1_deg, s.host.start_theta2_deg}};
  for (const auto& t : s.host.targets) targets.push_back({t.theta1_deg, t.theta2_deg});
  if (follow.empty()) follow.push_back({NAN, NAN});
  if (hits.empty()) hits.push_back({NAN, NAN});
  if (leaves.empty()) leaves.push_back({NAN, NAN});
  tr::write_gnuplot_data(dir / "plot_obstacles.dat", {"theta1_deg", "theta2_deg", "obstacle"},
                         obstacle_image(s));
  tr::write_gnuplot_data(dir / "plot_path.dat", {"theta1_deg", "theta2_deg"}, path);
  tr::write_gnuplot_data(dir / "plot_follow.dat", {"theta1_deg", "theta2_deg"}, follow);
  tr::write_gnuplot_data(dir / "plot_hits.dat", {"theta1_deg", "theta2_deg"}, hits);
  tr::write_gnuplot_data(dir / "plot_leaves.dat", {"theta1_deg", "theta2_deg"}, leaves);
  tr::write_gnuplot_data(dir / "plot_targets.dat", {"theta1_deg", "theta2_deg"}, targets);
  const auto& g = s.arm.geometry;
  auto num = [](double v) { return tr::format_double(v); };
  std::string body;
  body += "set title " + tr::gnuplot_quote("Configuration space: " + s.name) + "\n";
  body += "set xlabel 'Theta 1 (deg)'\nset ylabel 'Theta 2 (deg)'\nset size ratio -1\n";
  body += "set xrange [" + num(g.theta1_min_deg) + ":" + num(g.theta1_max_deg) + "]\n";
  body += "set yrange [" + num(g.theta2_min_deg) + ":" + num(g.theta2_max_deg) + "]\n";
  body += "set palette defined (0 'white', 1 '#707070')\nset cbrange [0:1]\nunset colorbox\n";
  body += "set key outside below horizontal\nset grid front lc rgb '#cccccc'\n";
  body +=
      "plot 'plot_obstacles.dat' using 1:2:3 with image notitle, \\\n"
      "  keyentry with boxes fs solid 1.0 fc rgb '#707070' title 'true C-space obstacle', \\\n"
      "  'plot_path.dat' using 1:2 with lines lw 1 lc rgb '#1f4fbf' title 'path', \\\n"
      "  'plot_follow.dat' using 1:2 with points pt 7 ps 0.5 lc rgb '#d62728' title 'contour "
      "following', \\\n"
      "  'plot_hits.dat' using 1:2 with points pt 9 ps 1.6 lc rgb '#ff7f0e' title 'hit H', \\\n"
      "  'plot_leaves.dat' using 1:2 with points pt 5 ps 1.3 lc rgb '#2ca02c' title 'leave L', \\\n"
      "  'plot_targets.dat' using 1:2 with points pt 6 ps 2 lw 2 lc rgb 'black' title 'start / "
      "targets'\n";
  std::string script =
      tr::gnuplot_terminal(tr::PlotFormat::kPng, 900, 1000, "cspace_path.png") + body;
  script += tr::gnuplot_terminal(tr::PlotFormat::kSvg, 900, 1000, "cspace_path.svg") + "replot\n";
  tr::run_gnuplot(dir, "cspace_path.gp", script);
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

// Workspace snapshots: the arm at evenly spaced instants over the obstacles.
void workspace_plot(const scenario::Scenario& s, const fs::path& dir, const tr::SignalTrace& sig) {
  const models::World world(s.world, s.arm.geometry);
  const models::ArmKinematics& kin = world.kinematics();
  std::vector<std::vector<double>> obstacles, arms, last;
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
  const auto& t1 = column(sig, "theta1_rad", "signals.csv");
  const auto& t2 = column(sig, "theta2_rad", "signals.csv");
  const std::size_t n = sig.rows(), snaps = 12;
  for (std::size_t k = 0; k < snaps && n > 0; ++k) {
    const std::size_t i = k * (n - 1) / (snaps - 1);
    const models::JointAngles q{t1.number(i), t2.number(i)};
    add_box(k + 1 == snaps ? last : arms, kin.upper_arm(q));
    add_box(k + 1 == snaps ? last : arms, kin.forearm(q));
  }
  if (obstacles.empty()) obstacles.push_back({NAN, NAN});
  if (arms.empty()) arms.push_back({NAN, NAN});
  if (last.empty()) last.push_back({NAN, NAN});
  tr::write_gnuplot_data(dir / "plot_ws_obstacles.dat", {"x_m", "y_m"}, obstacles);
  tr::write_gnuplot_data(dir / "plot_ws_arms.dat", {"x_m", "y_m"}, arms);
  tr::write_gnuplot_data(dir / "plot_ws_last.dat", {"x_m", "y_m"}, last);
  std::string script = tr::gnuplot_terminal(tr::PlotFormat::kPng, 900, 800, "workspace.png");
  script += "set title " + tr::gnuplot_quote("Workspace snapshots: " + s.name) + "\n";
  script += "set xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\nset grid\n";
  script += "set xrange [-1:1]\nset yrange [-0.6:1.1]\nset key outside below horizontal\n";
  script +=
      "plot 'plot_ws_obstacles.dat' using 1:2 with filledcurves closed fc rgb '#707070' title "
      "'obstacles', \\\n"
      "  'plot_ws_arms.dat' using 1:2 with lines lc rgb '#9ab4e6' title 'arm (snapshots)', \\\n"
      "  'plot_ws_last.dat' using 1:2 with lines lw 2 lc rgb '#1f4fbf' title 'arm (end)'\n";
  tr::run_gnuplot(dir, "workspace.gp", script);
}

}  // namespace

void write_run_plots(const scenario::Scenario& s, const fs::path& dir) {
  const tr::SignalTrace sig = tr::read_signal_trace(dir / "signals.csv");
  const tr::SignalTrace plan = tr::read_signal_trace(dir / "planner.csv");
  cspace_plot(s, dir, sig, plan);
  workspace_plot(s, dir, sig);
}

}  // namespace skinsim::report
