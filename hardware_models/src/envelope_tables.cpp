// Envelope calibration tables: the settled v1 and v2 rises of the circuit over a grid of
// pulse photocurrent x ambient, built by running the circuit model to its periodic steady
// state. Kept in the disk cache (table_cache.h: the user's cache folder, keyed by the
// parameters and this code's version) unless --no-cache; in memory only by the caller.
#include "skinsim/hardware_models/envelope_tables.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <utility>

#include "skinsim/core/error.h"
#include "skinsim/hardware_models/envelope_model.h"
#include "skinsim/hardware_models/table_cache.h"

namespace skinsim::hardware_models::envelope {
namespace {

// Pulse photocurrent grid in units of the lock threshold; ambient grid in amperes.
const std::vector<double> kPulseGridRel = {0.0, 0.125, 0.25, 0.5, 0.75, 1.0,  1.5,  2.0,  3.0,
                                           4.0, 5.0,   6.0,  8.0, 11.0, 16.0, 23.0, 32.0, 64.0};
const std::vector<double> kAmbientGridA = {0.0, 1e-6, 2e-6, 4e-6, 8e-6, 16e-6};

// Fritsch-Carlson slope of the monotone cubic through (x, y) at node k.
double node_slope(const std::vector<double>& x, const double* y, std::size_t k) {
  const std::size_t n = x.size();
  auto secant = [&](std::size_t j) { return (y[j + 1] - y[j]) / (x[j + 1] - x[j]); };
  if (k == 0) return secant(0);
  if (k == n - 1) return secant(n - 2);
  const double a = secant(k - 1), b = secant(k);
  if (a * b <= 0.0) return 0.0;
  const double wa = 2.0 * (x[k + 1] - x[k]) + (x[k] - x[k - 1]);
  const double wb = (x[k + 1] - x[k]) + 2.0 * (x[k] - x[k - 1]);
  return (wa + wb) / (wa / a + wb / b);  // weighted harmonic mean keeps monotonicity
}

// Where xq falls on the grid x: interval i and the fraction t in it (clamped to the ends).
struct Bracket {
  std::size_t i = 0;
  double t = 0.0;
};
Bracket bracket(const std::vector<double>& x, double xq) {
  if (xq <= x.front()) return {0, 0.0};
  if (xq >= x.back()) return {x.size() - 2, 1.0};
  const std::size_t i =
      static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), xq) - x.begin()) - 1;
  return {i, (xq - x[i]) / (x[i + 1] - x[i])};
}

// Monotone cubic (Fritsch-Carlson) interpolation of y(x) at a bracketed point; `slope`,
// when given, holds node_slope(x, y, k) for every node k (the same numbers, computed once).
double monotone_cubic(const std::vector<double>& x, const double* y, const Bracket& b,
                      const double* slope = nullptr) {
  const std::size_t i = b.i;
  const double t = b.t, h = x[i + 1] - x[i];
  if (t == 0.0) return y[i];
  if (t == 1.0) return y[i + 1];
  const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
  const double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
  const double m0 = slope ? slope[i] : node_slope(x, y, i);
  const double m1 = slope ? slope[i + 1] : node_slope(x, y, i + 1);
  return h00 * y[i] + h10 * h * m0 + h01 * y[i + 1] + h11 * h * m1;
}

// node_slope at every pulse node of every ambient column of `table`.
std::vector<double> pulse_slopes(const std::vector<double>& pulse_grid, std::size_t ambients,
                                 const std::vector<double>& table) {
  const std::size_t np = pulse_grid.size();
  if (np < 2 || table.size() != ambients * np) return {};  // no cubic to interpolate
  std::vector<double> slopes(table.size());
  for (std::size_t a = 0; a < ambients; ++a)
    for (std::size_t k = 0; k < np; ++k)
      slopes[a * np + k] = node_slope(pulse_grid, table.data() + a * np, k);
  return slopes;
}

// The ambient grid is refined where it is too coarse for the circuit (envelope_tables.h):
// the loss of lock near 9-10 uA (module 2: analog out 3.69 V at 8 uA, 4.89 V at 10 uA for a
// pulse of 3x lock) is such a place; the base grid's cubic put 3.83 V at 10 uA.
constexpr double kRefineOut_v = kTableRefineOut_v;
constexpr double kMinAmbientStep_a = kTableMinAmbientStep_a;

struct Column {
  std::vector<double> v1, v2;  // rises at the pulse grid's nodes
};

// The circuit's settled rises, each (pulse, ambient) run once: a refinement pass tries
// points the pass before tried already (a node inserted to the right of an interval moves
// the cubic in it, so the passes repeat until none inserts). Looked up only: the order of
// the runs and so the tables are the same as without it.
class Circuit {
 public:
  Circuit(const ReceiverParams& p, const ModuleParams& m) : p_(p), m_(m) {}
  std::pair<double, double> rises(double pulse_a, double ambient_a) {
    const auto key = std::make_pair(pulse_a, ambient_a);
    if (auto it = runs_.find(key); it != runs_.end()) return it->second;
    const CircuitSteadyState s = circuit_steady_state(p_, m_, pulse_a, ambient_a);
    const std::pair<double, double> r{s.v1_mean_v - p_.v1_quiescent_v,
                                      s.v2_mean_v - p_.v2_quiescent_v};
    runs_.emplace(key, r);
    return r;
  }
  double v1(double pulse_a, double ambient_a) { return rises(pulse_a, ambient_a).first; }
  std::size_t runs() const { return runs_.size(); }

 private:
  const ReceiverParams& p_;
  const ModuleParams& m_;
  std::map<std::pair<double, double>, std::pair<double, double>> runs_;
};

// Node j of column c from the circuit's steady state at (pulse, ambient).
void run_node(Circuit& circuit, double pulse_a, double ambient_a, Column& c, std::size_t j) {
  std::tie(c.v1[j], c.v2[j]) = circuit.rises(pulse_a, ambient_a);
}

Column column(Circuit& circuit, const std::vector<double>& pulses, double ambient_a) {
  Column c{std::vector<double>(pulses.size()), std::vector<double>(pulses.size())};
  for (std::size_t j = 0; j < pulses.size(); ++j) run_node(circuit, pulses[j], ambient_a, c, j);
  return c;
}

// The cubic in ambient through the columns at pulse node k, at ambient x.
double cubic_at(const std::vector<double>& nodes, const std::vector<Column>& cols, std::size_t k,
                double x, std::vector<double> Column::*rise = &Column::v1) {
  std::vector<double> y(nodes.size());
  for (std::size_t a = 0; a < nodes.size(); ++a) y[a] = (cols[a].*rise)[k];
  return monotone_cubic(nodes, y.data(), bracket(nodes, x));
}

// One pass of the pulse grid's refinement on the ambient columns `cols` (envelope_tables.h),
// left to right (deterministic): each interval from kTableRefinePulseFromRel on is tried at
// its midpoint on every column; where the cubic through the pulse nodes misses the circuit
// there, the midpoint joins the grid. Returns whether it inserted a node.
bool refine_pulses(Circuit& circuit, double lock_a, double tol_v,
                   const std::vector<double>& ambients, std::vector<double>& pulses,
                   std::vector<Column>& cols) {
  bool inserted = false;
  for (std::size_t j = 0; j + 1 < pulses.size();) {
    const double a = pulses[j], b = pulses[j + 1];
    if (a < kTableRefinePulseFromRel * lock_a * (1 - 1e-12) ||
        b - a <= 1.001 * kTableMinPulseStepRel * a) {
      ++j;
      continue;
    }
    const double mid = 0.5 * (a + b);
    bool refine = false;
    for (std::size_t c = 0; c < cols.size() && !refine; ++c)
      refine = std::abs(monotone_cubic(pulses, cols[c].v1.data(), bracket(pulses, mid)) -
                        circuit.v1(mid, ambients[c])) > tol_v;
    if (!refine) {
      ++j;
      continue;
    }
    const auto at = static_cast<std::ptrdiff_t>(j) + 1;
    pulses.insert(pulses.begin() + at, mid);
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const auto [v1, v2] = circuit.rises(mid, ambients[c]);
      cols[c].v1.insert(cols[c].v1.begin() + at, v1);
      cols[c].v2.insert(cols[c].v2.begin() + at, v2);
    }
    inserted = true;
  }
  return inserted;
}

// One pass of the ambient grid's refinement (envelope_tables.h), left to right: only pulse
// nodes whose rise changes by more than the tolerance across an interval are tried, at its
// midpoint; the rise is monotone in ambient there, and so is the cubic, so both lie between
// the ends. Beyond the base pulse grid the rise dips and rises again before the loss of
// lock (module 4 at 128x lock: 3.963, 3.953, 3.886, 4.07 V x gain at 4, 7, 8, 9 uA), so
// there the quarter points are tried too. Returns whether it inserted a node.
bool refine_ambients(Circuit& circuit, double lock_a, double tol_v,
                     const std::vector<double>& pulses, std::vector<double>& nodes,
                     std::vector<Column>& cols) {
  const std::size_t np = pulses.size();
  bool inserted = false;
  for (std::size_t k = 0; k + 1 < nodes.size();) {
    const double a = nodes[k], b = nodes[k + 1];
    if (b - a <= 1.001 * kMinAmbientStep_a) {
      ++k;
      continue;
    }
    const double mid = 0.5 * (a + b);
    auto beyond = [&](std::size_t j) {
      return pulses[j] > kBaseTablePulseRel * lock_a * (1 + 1e-12);
    };
    auto flat = [&](std::size_t j) { return std::abs(cols[k].v1[j] - cols[k + 1].v1[j]) <= tol_v; };
    bool refine = false;
    for (std::size_t j = 0; j < np && !refine; ++j) {
      if (flat(j)) continue;
      for (double f : {0.5, 0.25, 0.75}) {
        if (f != 0.5 && !beyond(j)) break;
        const double x = a + f * (b - a);
        refine = refine || std::abs(cubic_at(nodes, cols, j, x) - circuit.v1(pulses[j], x)) > tol_v;
      }
    }
    if (!refine) {
      ++k;
      continue;
    }
    // The new column: the circuit where the rise may change across the interval, the cubic
    // where it changes by less than the tolerance (and so is within it).
    Column c{std::vector<double>(np), std::vector<double>(np)};
    for (std::size_t j = 0; j < np; ++j) {
      if (flat(j)) {
        c.v1[j] = cubic_at(nodes, cols, j, mid);
        c.v2[j] = cubic_at(nodes, cols, j, mid, &Column::v2);
      } else {
        run_node(circuit, pulses[j], mid, c, j);
      }
    }
    nodes.insert(nodes.begin() + static_cast<std::ptrdiff_t>(k) + 1, mid);
    cols.insert(cols.begin() + static_cast<std::ptrdiff_t>(k) + 1, std::move(c));
    inserted = true;
  }
  return inserted;
}

// Runs the circuit over the grid, refining it in pulse (on the base ambient columns) and
// then in ambient, each until a pass inserts no node.
EnvelopeTables build(const ReceiverParams& p, const ModuleParams& m,
                     const std::vector<double>& ambient_grid_a,
                     const std::vector<double>& pulse_grid_rel) {
  EnvelopeTables t;
  t.lock_threshold_a = lock_threshold_photocurrent_a(p, m);
  for (double r : pulse_grid_rel) t.pulse_grid_a.push_back(r * t.lock_threshold_a);
  const double tol_v = kRefineOut_v / std::max(std::abs(p.out_gain), 1e-300);  // in v1's rise
  Circuit circuit(p, m);
  std::vector<Column> cols;
  for (double amb : ambient_grid_a) cols.push_back(column(circuit, t.pulse_grid_a, amb));
  while (refine_pulses(circuit, t.lock_threshold_a, tol_v, ambient_grid_a, t.pulse_grid_a, cols)) {
  }
  std::vector<double> nodes = ambient_grid_a;
  while (refine_ambients(circuit, t.lock_threshold_a, tol_v, t.pulse_grid_a, nodes, cols)) {
  }
  t.ambient_grid_a = nodes;
  for (const Column& c : cols) {
    t.v1_rise_v.insert(t.v1_rise_v.end(), c.v1.begin(), c.v1.end());
    t.v2_rise_v.insert(t.v2_rise_v.end(), c.v2.begin(), c.v2.end());
  }
  return t;
}

// Whether `refined` holds every node of `base` and ends where it does.
bool refines(const std::vector<double>& refined, const std::vector<double>& base) {
  return std::is_sorted(refined.begin(), refined.end()) &&
         std::includes(refined.begin(), refined.end(), base.begin(), base.end()) &&
         !refined.empty() && refined.back() == base.back();
}

// A cached table on this build's grid: pulse and ambient grids that hold the base grids'
// nodes (the pulse grid's: its lock threshold times the relative grid, exactly), refined
// between them.
bool on_this_grid(const EnvelopeTables& t, const std::vector<double>& ambient_grid_a,
                  const std::vector<double>& pulse_grid_rel) {
  if (!refines(t.ambient_grid_a, ambient_grid_a)) return false;
  // The pulse grid, or one ended doublings lower where the circuit failed (build_reaching).
  for (std::size_t n = pulse_grid_rel.size(); n >= kPulseGridRel.size(); --n) {
    std::vector<double> pulses;
    for (std::size_t i = 0; i < n; ++i) pulses.push_back(pulse_grid_rel[i] * t.lock_threshold_a);
    if (refines(t.pulse_grid_a, pulses)) return true;
  }
  return false;
}

// build() on the extended pulse grid; where the circuit fails to integrate somewhere beyond
// the base grid (CVODE's error test at 1e-11 s steps, with some parameters near 8192x lock)
// the grid ends one doubling lower, down to the base grid (whose failure is the error, as
// before): a run that never sees that light still runs, and an envelope receiver given it
// refuses it (envelope_receiver.cpp). Deterministic: the same parameters fail alike.
EnvelopeTables build_reaching(const ReceiverParams& p, const ModuleParams& m,
                              const std::vector<double>& ambient_grid_a,
                              std::vector<double> pulse_grid_rel) {
  for (;;) {
    try {
      return build(p, m, ambient_grid_a, pulse_grid_rel);
    } catch (const NumericalError&) {
      if (pulse_grid_rel.size() <= kPulseGridRel.size()) throw;
      pulse_grid_rel.pop_back();
    }
  }
}

}  // namespace

std::vector<double> ambient_grid_for(double max_ambient_a) {
  if (!(max_ambient_a <= kMaxTableAmbientA))  // NaN too
    throw InputError("an ambient photocurrent of " + std::to_string(max_ambient_a * 1e6) +
                     " uA (hardware.optics.ambient_dc_a + ambient_ripple_a + the lamps of "
                     "detector_blinded faults) is beyond the envelope receiver's range (" +
                     std::to_string(kMaxTableAmbientA * 1e6) +
                     " uA): the phototransistor is deep in saturation there");
  std::vector<double> grid = kAmbientGridA;
  while (grid.back() < max_ambient_a) grid.push_back(2 * grid.back());
  return grid;
}

std::vector<double> pulse_grid_rel_for(double max_pulse_rel) {
  if (!(max_pulse_rel <= kMaxTablePulseRel))  // NaN too
    throw InputError("a pulse photocurrent of " + std::to_string(max_pulse_rel) +
                     " lock thresholds (the module's light ceiling: optics_bound.h) is beyond "
                     "the envelope receiver's range (" +
                     std::to_string(kMaxTablePulseRel) + ")");
  std::vector<double> grid = kPulseGridRel;
  while (grid.back() < max_pulse_rel) grid.push_back(2 * grid.back());
  return grid;
}

double EnvelopeTables::interpolate(const std::vector<double>& table, double pulse_a,
                                   double ambient_a) const {
  const std::size_t np = pulse_grid_a.size(), na = ambient_grid_a.size();
  const Bracket bp = bracket(pulse_grid_a, pulse_a);
  std::vector<double> column(na);
  for (std::size_t a = 0; a < na; ++a)
    column[a] = monotone_cubic(pulse_grid_a, table.data() + a * np, bp);
  return monotone_cubic(ambient_grid_a, column.data(), bracket(ambient_grid_a, ambient_a));
}

void EnvelopeTables::rises_at_ambients(double pulse_a, const double* ambient_a, std::size_t n,
                                       double* v1_rise_out, double* v2_rise_out) const {
  constexpr std::size_t kMaxAmbient = 64;
  const std::size_t np = pulse_grid_a.size(), na = ambient_grid_a.size();
  double c1[kMaxAmbient], c2[kMaxAmbient];
  if (na > kMaxAmbient) {
    for (std::size_t k = 0; k < n; ++k) {
      v1_rise_out[k] = v1_rise(pulse_a, ambient_a[k]);
      v2_rise_out[k] = v2_rise(pulse_a, ambient_a[k]);
    }
    return;
  }
  const Bracket bp = bracket(pulse_grid_a, pulse_a);
  const bool slopes =
      v1_pulse_slope_v.size() == v1_rise_v.size() && v2_pulse_slope_v.size() == v2_rise_v.size();
  for (std::size_t a = 0; a < na; ++a) {
    c1[a] = monotone_cubic(pulse_grid_a, v1_rise_v.data() + a * np, bp,
                           slopes ? v1_pulse_slope_v.data() + a * np : nullptr);
    c2[a] = monotone_cubic(pulse_grid_a, v2_rise_v.data() + a * np, bp,
                           slopes ? v2_pulse_slope_v.data() + a * np : nullptr);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const Bracket ba = bracket(ambient_grid_a, ambient_a[k]);
    v1_rise_out[k] = monotone_cubic(ambient_grid_a, c1, ba);
    v2_rise_out[k] = monotone_cubic(ambient_grid_a, c2, ba);
  }
}

void EnvelopeTables::prepare_slopes() {
  v1_pulse_slope_v = pulse_slopes(pulse_grid_a, ambient_grid_a.size(), v1_rise_v);
  v2_pulse_slope_v = pulse_slopes(pulse_grid_a, ambient_grid_a.size(), v2_rise_v);
}

std::string tables_cache_key(const ReceiverParams& params, const ModuleParams& module,
                             int code_version, double max_ambient_a, double max_pulse_rel) {
  // Every parameter, IC4's too: its carriers are CVODE states, so its gain moves the step
  // sizes and with them the v1 / v2 means at the tolerance level (a key without IC4's
  // fields served one command's table to another, whose own build differs by ~1e-4).
  std::string key = table_cache_key(params, module, code_version);
  // A grid extended for a bright scene is another table; the default grid keeps its key.
  const std::vector<double> grid = ambient_grid_for(max_ambient_a);
  if (grid.size() > kAmbientGridA.size())
    key += "\nambient_grid_top_a " + std::to_string(grid.back());
  // So is a pulse grid extended for a module's light ceiling.
  const std::vector<double> pulses = pulse_grid_rel_for(max_pulse_rel);
  if (pulses.size() > kPulseGridRel.size())
    key += "\npulse_grid_top_rel " + std::to_string(pulses.back());
  return key;
}

std::filesystem::path tables_cache_file(const ReceiverParams& params, const ModuleParams& module,
                                        double max_ambient_a, double max_pulse_rel) {
  const std::filesystem::path dir = table_cache_dir();
  if (dir.empty()) return {};
  return dir / table_cache_file_name(tables_cache_key(params, module, kTablesCodeVersion,
                                                      max_ambient_a, max_pulse_rel));
}

std::shared_ptr<const EnvelopeTables> load_tables(const ReceiverParams& params,
                                                  const ModuleParams& module, double max_ambient_a,
                                                  double max_pulse_a) {
  const std::vector<double> grid = ambient_grid_for(max_ambient_a);
  // The pulse grid is in lock thresholds (kept on disk: calibration_cache.h).
  const double max_pulse_rel =
      max_pulse_a > 0 ? max_pulse_a / lock_threshold_photocurrent_a(params, module) : 0.0;
  const std::vector<double> pulses = pulse_grid_rel_for(max_pulse_rel);
  const std::string key =
      tables_cache_key(params, module, kTablesCodeVersion, max_ambient_a, max_pulse_rel);
  const std::filesystem::path file =
      table_cache_enabled() ? tables_cache_file(params, module, max_ambient_a, max_pulse_rel)
                            : std::filesystem::path();
  auto tables = std::make_shared<EnvelopeTables>();
  if (file.empty() || !read_table_file(file, key, *tables) ||
      !on_this_grid(*tables, grid, pulses)) {
    *tables = build_reaching(params, module, grid, pulses);
    if (!file.empty()) write_table_file(file, key, *tables);
  }
  tables->prepare_slopes();
  return tables;
}

}  // namespace skinsim::hardware_models::envelope
