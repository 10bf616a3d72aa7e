// A stand-alone run of the PUMA servo for tests and benchmarks: inner ticks every inner
// period and command ticks every command period from t = 0 (integer SimTime schedule;
// at a shared instant the command tick runs first), with the command bytes supplied by a
// callback. The co-simulation kernel drives PumaServo itself instead.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <vector>

#include "skinsim/core/sim_time.h"
#include "skinsim/models/puma_servo.h"

namespace skinsim::models {

// The state right after one inner tick.
struct ServoSample {
  double t_s = 0;
  JointAngles q;                // true position
  Eigen::Vector2d omega_rad_s;  // true velocity
  Eigen::Vector2d torque_nm;    // torque held from this tick
  JointAngles reference;        // reference at this tick
};

// The position reported at one command tick.
struct ServoReport {
  double t_s = 0;
  EncoderCounts counts;
};

struct ServoRun {
  std::vector<ServoSample> samples;  // every inner tick (if requested)
  std::vector<ServoReport> reports;  // every command tick
  JointAngles final_q;
  Eigen::Vector2d final_omega_rad_s;
};

// Bytes for command tick k, given the position reported so far (before tick k).
using CommandSource = std::function<CommandBytes(std::int64_t k, const JointAngles& reported)>;

// Runs from q0 at rest for `duration` (ticks at t < duration, state advanced to duration),
// with command ticks every `command_period` (the reference PUMA cycle by default).
ServoRun simulate(const PumaServo& servo, const JointAngles& q0, SimTime duration,
                  const CommandSource& commands, bool record_samples = true,
                  SimTime command_period = SimTime::ms(36));

}  // namespace skinsim::models
