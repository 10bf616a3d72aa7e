// The key-by-key description of every parameter struct (one visit() per struct). The
// definitions live in scenario/src/keys_{models,hardware,controller,run,faults}.cpp; add a line
// there for every field you add to a parameter struct.
#pragma once

#include "skinsim/scenario/scenario.h"
#include "skinsim/scenario/visitor.h"

namespace skinsim::models {
void visit(scenario::ParamVisitor& v, ArmGeometryParams& p);
void visit(scenario::ParamVisitor& v, ArmDynamicsParams& p);
void visit(scenario::ParamVisitor& v, ServoParams& p);
void visit(scenario::ParamVisitor& v, ArmParams& p);
void visit(scenario::ParamVisitor& v, ObstacleParams& p);
void visit(scenario::ParamVisitor& v, WorldParams& p);
}  // namespace skinsim::models

namespace skinsim::hardware_models {
void visit(scenario::ParamVisitor& v, SkinLayoutParams& p);
void visit(scenario::ParamVisitor& v, OpticsParams& p);
void visit(scenario::ParamVisitor& v, ReceiverParams& p);
void visit(scenario::ParamVisitor& v, ModuleParams& p);
void visit(scenario::ParamVisitor& v, AdcParams& p);
void visit(scenario::ParamVisitor& v, CostEntry& p);
void visit(scenario::ParamVisitor& v, HardwareParams& p);
void visit(scenario::ParamVisitor& v, InterferenceSignalParams& p);  // keys_interference.cpp
void visit(scenario::ParamVisitor& v, InterferenceParams& p);
}  // namespace skinsim::hardware_models

namespace skinsim::controller {
void visit(scenario::ParamVisitor& v, SensconParams& p);
void visit(scenario::ParamVisitor& v, PlannerParams& p);
void visit(scenario::ParamVisitor& v, ControllerParams& p);
}  // namespace skinsim::controller

namespace skinsim::scenario {
// `allow_zero_period`: Senscon's period 0 means a free-running poll loop; a period given is
// at least `min_period_s`.
void visit(ParamVisitor& v, ClockParams& p, bool allow_zero_period, double min_period_s);
void visit(ParamVisitor& v, ComputersParams& p);
void visit(ParamVisitor& v, TargetParams& p);
void visit(ParamVisitor& v, HostParams& p);
void visit(ParamVisitor& v, TaskParams& p);
void visit(ParamVisitor& v, ChainParams& p);
void visit(ParamVisitor& v, ConstraintParams& p);
void visit(ParamVisitor& v, TimingModelParams& p);
void visit(ParamVisitor& v, ExpectParams& p);
void visit(ParamVisitor& v, SimParams& p);
void visit(ParamVisitor& v, FaultParams& p);  // keys_faults.cpp
// The whole scenario, plus the checks that span sections (task operations vs the cost
// table, one module entry per layout module, ...).
void visit(ParamVisitor& v, Scenario& s);
}  // namespace skinsim::scenario
