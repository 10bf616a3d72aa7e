// Calibration tables of the envelope receiver, built from circuit steady states.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "skinsim/hardware_models/hardware_params.h"

namespace skinsim::hardware_models::envelope {

// The version of the table code, part of every cache key (table_cache.h): bump it whenever
// the circuit model, its integration or the table construction (grids, steady-state
// criterion) changes what a table holds, so a cache written by an older build is never
// read. v6: caches of v5 were found written with an older lock threshold; v7: the cache
// file gained a checksum and the key the SUNDIALS version; v8: the ambient grid is refined
// where the cubic misses the circuit (envelope_tables.cpp); v9: the pulse grid reaches the
// module's light ceiling and is refined where the cubic misses the circuit.
inline constexpr int kTablesCodeVersion = 9;

// The tables' base ambient grid (refined between its nodes where the circuit needs it,
// envelope_tables.cpp): 0, 1, 2, 4, 8, 16 uA, doubled on until it reaches
// max_ambient_a (the brightest DC + ripple a scene can put on a detector), so no input
// falls beyond the grid; more than kMaxTableAmbientA is an InputError.
inline constexpr double kMaxTableAmbientA =
    4.096e-3;  // 16 uA x 2^8: two 1 mA lamps with 1 mA ripple
std::vector<double> ambient_grid_for(double max_ambient_a);

// Refinement of the ambient grid: between two nodes the circuit is run at the midpoint for
// the pulse nodes whose rise changes across the interval by more than kTableRefineOut_v at
// analog out (v1's rise times IC4's gain); where the cubic through the nodes misses it by
// more, the midpoint becomes a node and both halves are examined again, down to intervals
// of kTableMinAmbientStep_a. The rise is monotone in ambient, so a pulse node whose ends
// differ by less than the tolerance is within it all along (the new node takes the cubic's
// value there). Beyond the base pulse grid the rise dips and rises again before the loss of
// lock, so there the quarter points are tried too.
// Passes repeat until none inserts a node (a node moves the cubic in its neighbours too).
// Within an interval of the minimum width the cubic can still miss a loss of lock by up
// to the ends' difference.
inline constexpr double kTableRefineOut_v = 0.04;  // about two ADC counts (5 V / 256 each)
inline constexpr double kTableMinAmbientStep_a = 0.25e-6;

// The tables' base pulse grid in lock thresholds, 0 to 64, doubled on until it reaches
// max_pulse_rel (the brightest pulse light a detector of the module can receive, over its
// lock threshold: optics_bound.h), so no input of a run falls beyond the grid; more than
// kMaxTablePulseRel is an InputError.
inline constexpr double kBaseTablePulseRel = 64;
inline constexpr double kMaxTablePulseRel = 64 * 1024;  // 3.3 mA at a 50 nA lock threshold
std::vector<double> pulse_grid_rel_for(double max_pulse_rel);

// Refinement of the pulse grid, on the base ambient columns before the ambient refinement:
// at the midpoint of an interval the circuit is run at every such column, and where the
// cubic through the pulse nodes misses it by more than kTableRefineOut_v at analog out the
// midpoint becomes a node (both halves examined again, passes repeated), down to intervals of
// kTableMinPulseStepRel of their lower node. The rise is not monotone in the pulse (the
// limiter saturates beyond about 32x lock and v1's rise falls again), so every column is
// run. Only intervals from kTableRefinePulseFromRel on are examined: below it the base
// grid is what the paper goldens were made with (docs/receiver.md, "Pulse range").
inline constexpr double kTableMinPulseStepRel = 1.0 / 16;
inline constexpr double kTableRefinePulseFromRel = 32;

struct EnvelopeTables {
  double lock_threshold_a = 0.0;
  std::vector<double> pulse_grid_a, ambient_grid_a;
  std::vector<double> v1_rise_v, v2_rise_v;  // [ambient index * pulses + pulse index]
  // The monotone cubic's node slopes in the pulse direction, laid out as the rises, filled
  // by prepare_slopes() (load_tables does); rises_at_ambients uses them when their sizes
  // match the tables, so call prepare_slopes() again after changing a table.
  std::vector<double> v1_pulse_slope_v, v2_pulse_slope_v;
  void prepare_slopes();
  // Monotone cubic in pulse photocurrent, then in ambient; flat outside the grid (the
  // envelope receiver refuses a pulse or an ambient beyond it: envelope_receiver.cpp).
  double interpolate(const std::vector<double>& table, double pulse_a, double ambient_a) const;
  double v1_rise(double pulse_a, double ambient_a) const {
    return interpolate(v1_rise_v, pulse_a, ambient_a);
  }
  double v2_rise(double pulse_a, double ambient_a) const {
    return interpolate(v2_rise_v, pulse_a, ambient_a);
  }
  // Both rises at one pulse photocurrent and n ambients (the same interpolation as
  // v1_rise / v2_rise, with the pulse direction computed once).
  void rises_at_ambients(double pulse_a, const double* ambient_a, std::size_t n,
                         double* v1_rise_out, double* v2_rise_out) const;
};

// The tables for a parameter set (every field, IC4's too: see tables_cache_key): read
// from the disk cache (table_cache.h) when it holds them, else built from circuit runs
// (about 110 steady states) and written there; neither while the cache is switched off
// (--no-cache). Nothing is kept in memory: the caller keeps the result
// (ReceiverModel::tables) for as long as it needs it.
// max_ambient_a extends the ambient grid (ambient_grid_for), max_pulse_a the pulse grid
// (pulse_grid_rel_for, over the module's lock threshold).
std::shared_ptr<const EnvelopeTables> load_tables(const ReceiverParams& params,
                                                  const ModuleParams& module,
                                                  double max_ambient_a = 0, double max_pulse_a = 0);
// The cache key (table_cache.h) and file that load_tables uses for these parameters (the
// file empty: no cache folder); max_pulse_rel in lock thresholds.
std::string tables_cache_key(const ReceiverParams& params, const ModuleParams& module,
                             int code_version = kTablesCodeVersion, double max_ambient_a = 0,
                             double max_pulse_rel = 0);
std::filesystem::path tables_cache_file(const ReceiverParams& params, const ModuleParams& module,
                                        double max_ambient_a = 0, double max_pulse_rel = 0);

}  // namespace skinsim::hardware_models::envelope
