// A whole run, as one value: every parameter of SYSTEM.md with its reference default.
#pragma once

#include <string>

#include "skinsim/controller/controller_params.h"
#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/hardware_models/interference.h"
#include "skinsim/models/arm_params.h"
#include "skinsim/models/world_params.h"
#include "skinsim/scenario/fault_params.h"
#include "skinsim/scenario/run_params.h"

namespace skinsim::scenario {

struct Scenario {
  std::string name = "reference";
  std::string description;
  models::ArmParams arm;
  models::WorldParams world;
  hardware_models::HardwareParams hardware;
  controller::ControllerParams controller;
  ComputersParams computers;
  HostParams host;
  TimingModelParams timing;
  ExpectParams expect;
  SimParams sim;
  hardware_models::InterferenceParams interference;  // the interference bench (studies)
  FaultList faults;                                  // injected hardware faults (fault_params.h)
};

}  // namespace skinsim::scenario
