// What the processes of a run share: the registers and lines between the computers (each
// written by one process, read by others) and the host's current leg.
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "skinsim/controller/shared_memory.h"
#include "skinsim/models/puma_servo.h"

namespace skinsim::scheduler::cosim {

struct Buses {
  controller::SharedMemory shm;                                 // Senscon -> Planner: tangents
  Eigen::Vector2d position_register = Eigen::Vector2d::Zero();  // Planner -> Senscon
  Eigen::Vector2d reported = Eigen::Vector2d::Zero();           // PUMA -> Planner
  models::CommandBytes command_register{0, 0};  // Planner -> PUMA (the host zeroes it: stop)
  int mux_address = -1;  // Senscon's select lines -> every module's pair mux (-1: none yet)
  // The host's leg (written by the host only).
  bool leg_active = false;
  std::size_t leg = 0;
  std::uint64_t leg_generation = 0;  // bumped at every leg start and end
};

}  // namespace skinsim::scheduler::cosim
