// A study file as written (private to sweep/src): the raw sections, read by visit() with
// the scenario loader's own visitor (study_keys.cpp), checked and turned into a Study by
// study_load.cpp.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fault_generator.h"
#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/scenario/fault_params.h"
#include "skinsim/scenario/visitor.h"
#include "skinsim/worlds/params.h"

namespace skinsim::sweep::detail {

struct HeaderFile {
  std::string name, kind, base_scenario;
  std::optional<hardware_models::Fidelity> fidelity;  // nullopt = each case's sim.fidelity
  bool shuffle = false;
  std::uint64_t seed = 0;
  std::uint64_t samples = 0;  // 0 = not given
};

struct WorldsFile {
  std::uint64_t seed = 0;
  worlds::WorldGenParams params;  // obstacles come from `obstacles`
  std::string obstacles;          // "MIN..MAX" or "N"; "" = the default range
};

struct ParameterFile {
  std::string key;
  std::vector<std::string> values;  // values: scenario text
  std::vector<double> range;        // range: [lo, hi]
  std::int64_t steps = 0;           // range: the number of values
  double min = 0, max = 0;          // random
  bool has_values = false, has_range = false, has_steps = false, has_random = false;
};

struct PlotFile {
  std::string type, x, y, z, series;
};

struct StudyFile {
  HeaderFile study;
  WorldsFile worlds;
  std::vector<ParameterFile> parameters;
  std::vector<PlotFile> plots;
  // Kind "faults": one case per fault (a faults: entry of the scenario) and per mutation
  // ("key=value", as --set takes it).
  std::vector<scenario::FaultParams> faults;
  std::vector<std::string> mutations;
  RandomFaultsSpec random_faults;  // random_faults: seeded faults after the faults: list
  bool has_random_faults = false;
  bool has_worlds = false, has_parameters = false, has_faults = false, has_mutations = false;
};

void visit(scenario::ParamVisitor& v, HeaderFile& h);
void visit(scenario::ParamVisitor& v, WorldsFile& w);
void visit(scenario::ParamVisitor& v, ParameterFile& p);
void visit(scenario::ParamVisitor& v, PlotFile& p);
void visit(scenario::ParamVisitor& v, RandomFaultsSpec& r);
void visit(scenario::ParamVisitor& v, StudyFile& f);

}  // namespace skinsim::sweep::detail
