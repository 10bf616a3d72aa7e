// Envelope calibration tables: the settled v1 and v2 rises of the circuit over a grid of
// pulse photocurrent x ambient, built by running the circuit model to its periodic steady
// state. Kept in the disk cache (table_cache.h: the user's cache folder, keyed by the
// parameters and this code's version) unless --no-cache; in memory only by the caller.
#include "skinsim/hardware_models/envelope_tables.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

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

// Node j of column c from the circuit's steady state at (pulse, ambient).
void run_node(const ReceiverParams& p, const ModuleParams& m, double pulse_a, double ambient_a,
              Column& c, std::size_t j) {
  const CircuitSteadyState s = circuit_steady_state(p, m, pulse_a, ambient_a);
  c.v1[j] = s.v1_mean_v - p.v1_quiescent_v;
  c.v2[j] = s.v2_mean_v - p.v2_quiescent_v;
}

Column column(const ReceiverParams& p, const ModuleParams& m, const std::vector<double>& pulses,
              double ambient_a) {
  Column c{std::vector<double>(pulses.size()), std::vector<double>(pulses.size())};
  for (std::size_t j = 0; j < pulses.size(); ++j) run_node(p, m, pulses[j], ambient_a, c, j);
  return c;
}

// The cubic in ambient through the columns at pulse node k, at ambient x.
double cubic_at(const std::vector<double>& nodes, const std::vector<Column>& cols, std::size_t k,
                double x, std::vector<double> Column::*rise = &Column::v1) {
  std::vector<double> y(nodes.size());
  for (std::size_t a = 0; a < nodes.size(); ++a) y[a] = (cols[a].*rise)[k];
  return monotone_cubic(nodes, y.data(), bracket(nodes, x));
}

// Runs the circuit over the grid, refining it in ambient. Only pulse nodes whose rise
// changes by more than the tolerance across an interval are tried at its midpoint: the
// rise is monotone in ambient there, and so is the cubic, so both lie between the ends.
EnvelopeTables build(const ReceiverParams& p, const ModuleParams& m,
                     const std::vector<double>& ambient_grid_a) {
  EnvelopeTables t;
  t.lock_threshold_a = lock_threshold_photocurrent_a(p, m);
  for (double r : kPulseGridRel) t.pulse_grid_a.push_back(r * t.lock_threshold_a);
  const std::size_t np = t.pulse_grid_a.size();
  const double tol_v = kRefineOut_v / std::max(std::abs(p.out_gain), 1e-300);  // in v1's rise
  std::vector<double> nodes = ambient_grid_a;
  std::vector<Column> cols;
  for (double amb : nodes) cols.push_back(column(p, m, t.pulse_grid_a, amb));
  for (std::size_t k = 0; k + 1 < nodes.size();) {  // left to right: deterministic
    const double a = nodes[k], b = nodes[k + 1];
    if (b - a <= 1.001 * kMinAmbientStep_a) {
      ++k;
      continue;
    }
    const double mid = 0.5 * (a + b);
    Column c;
    c.v1.assign(np, NAN);
    c.v2.assign(np, NAN);
    bool refine = false;
    for (std::size_t j = 0; j < np && !refine; ++j) {
      if (std::abs(cols[k].v1[j] - cols[k + 1].v1[j]) <= tol_v) continue;
      run_node(p, m, t.pulse_grid_a[j], mid, c, j);
      refine = std::abs(cubic_at(nodes, cols, j, mid) - c.v1[j]) > tol_v;
    }
    if (!refine) {
      ++k;
      continue;
    }
    // The rest of the new column: the circuit where the rise changes across the interval,
    // the cubic where it changes by less than the tolerance (and so is within it).
    for (std::size_t j = 0; j < np; ++j) {
      if (!std::isnan(c.v1[j])) continue;
      if (std::abs(cols[k].v1[j] - cols[k + 1].v1[j]) <= tol_v) {
        c.v1[j] = cubic_at(nodes, cols, j, mid);
        c.v2[j] = cubic_at(nodes, cols, j, mid, &Column::v2);
        continue;
      }
      run_node(p, m, t.pulse_grid_a[j], mid, c, j);
    }
    nodes.insert(nodes.begin() + static_cast<std::ptrdiff_t>(k) + 1, mid);
    cols.insert(cols.begin() + static_cast<std::ptrdiff_t>(k) + 1, std::move(c));
  }
  t.ambient_grid_a = nodes;
  for (const Column& c : cols) {
    t.v1_rise_v.insert(t.v1_rise_v.end(), c.v1.begin(), c.v1.end());
    t.v2_rise_v.insert(t.v2_rise_v.end(), c.v2.begin(), c.v2.end());
  }
  return t;
}

// A cached table on this build's grid: its lock threshold times the pulse grid, exactly,
// and an ambient grid that holds the base grid's nodes (refined between them).
bool on_this_grid(const EnvelopeTables& t, const std::vector<double>& ambient_grid_a) {
  if (t.pulse_grid_a.size() != kPulseGridRel.size() ||
      !std::is_sorted(t.ambient_grid_a.begin(), t.ambient_grid_a.end()) ||
      !std::includes(t.ambient_grid_a.begin(), t.ambient_grid_a.end(), ambient_grid_a.begin(),
                     ambient_grid_a.end()) ||
      t.ambient_grid_a.back() != ambient_grid_a.back())
    return false;
  for (std::size_t i = 0; i < kPulseGridRel.size(); ++i)
    if (t.pulse_grid_a[i] != kPulseGridRel[i] * t.lock_threshold_a) return false;
  return true;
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
                             int code_version, double max_ambient_a) {
  // Every parameter, IC4's too: its carriers are CVODE states, so its gain moves the step
  // sizes and with them the v1 / v2 means at the tolerance level (a key without IC4's
  // fields served one command's table to another, whose own build differs by ~1e-4).
  std::string key = table_cache_key(params, module, code_version);
  // A grid extended for a bright scene is another table; the default grid keeps its key.
  const std::vector<double> grid = ambient_grid_for(max_ambient_a);
  if (grid.size() > kAmbientGridA.size())
    key += "\nambient_grid_top_a " + std::to_string(grid.back());
  return key;
}

std::filesystem::path tables_cache_file(const ReceiverParams& params, const ModuleParams& module,
                                        double max_ambient_a) {
  const std::filesystem::path dir = table_cache_dir();
  if (dir.empty()) return {};
  return dir /
         table_cache_file_name(tables_cache_key(params, module, kTablesCodeVersion, max_ambient_a));
}

std::shared_ptr<const EnvelopeTables> load_tables(const ReceiverParams& params,
                                                  const ModuleParams& module,
                                                  double max_ambient_a) {
  const std::vector<double> grid = ambient_grid_for(max_ambient_a);
  const std::string key = tables_cache_key(params, module, kTablesCodeVersion, max_ambient_a);
  const std::filesystem::path file = table_cache_enabled()
                                         ? tables_cache_file(params, module, max_ambient_a)
                                         : std::filesystem::path();
  auto tables = std::make_shared<EnvelopeTables>();
  if (file.empty() || !read_table_file(file, key, *tables) || !on_this_grid(*tables, grid)) {
    *tables = build(params, module, grid);
    if (!file.empty()) write_table_file(file, key, *tables);
  }
  tables->prepare_slopes();
  return tables;
}

}  // namespace skinsim::hardware_models::envelope
