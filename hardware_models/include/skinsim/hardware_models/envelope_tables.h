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
// file gained a checksum and the key the SUNDIALS version.
inline constexpr int kTablesCodeVersion = 7;

struct EnvelopeTables {
  double lock_threshold_a = 0.0;
  std::vector<double> pulse_grid_a, ambient_grid_a;
  std::vector<double> v1_rise_v, v2_rise_v;  // [ambient index * pulses + pulse index]
  // The monotone cubic's node slopes in the pulse direction, laid out as the rises, filled
  // by prepare_slopes() (load_tables does); rises_at_ambients uses them when their sizes
  // match the tables, so call prepare_slopes() again after changing a table.
  std::vector<double> v1_pulse_slope_v, v2_pulse_slope_v;
  void prepare_slopes();
  // Monotone cubic in pulse photocurrent, then in ambient; flat outside the grid.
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
std::shared_ptr<const EnvelopeTables> load_tables(const ReceiverParams& params,
                                                  const ModuleParams& module);
// The cache key (table_cache.h) and file that load_tables uses for these parameters (the
// file empty: no cache folder).
std::string tables_cache_key(const ReceiverParams& params, const ModuleParams& module,
                             int code_version = kTablesCodeVersion);
std::filesystem::path tables_cache_file(const ReceiverParams& params, const ModuleParams& module);

}  // namespace skinsim::hardware_models::envelope
