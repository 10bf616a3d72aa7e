// Stand-alone servo run on an integer tick schedule (see servo_simulate.h).
#include "skinsim/models/servo_simulate.h"

#include <algorithm>

#include "skinsim/core/interrupt.h"

namespace skinsim::models {

ServoRun simulate(const PumaServo& servo, const JointAngles& q0, SimTime duration,
                  const CommandSource& commands, bool record_samples, SimTime command_period) {
  ServoRun run;
  PumaServoState s = servo.make_state(q0);
  const SimTime inner = servo.inner_period(), cmd = command_period;
  std::int64_t ki = 0, kc = 0;
  for (;;) {
    const SimTime ti = periodic_time(SimTime(), inner, ki);
    const SimTime tc = periodic_time(SimTime(), cmd, kc);
    const SimTime t = std::min(ti, tc);
    if (t >= duration) break;
    if (tc == t) {  // command tick first at a shared instant
      const CommandBytes b = commands(kc, servo.reported_position(s));
      servo.on_command_tick(s, t, b);
      run.reports.push_back({t.seconds(), s.reported_counts});
      ++kc;
    }
    if (ti == t) {
      if ((ki & 1023) == 0) throw_if_interrupted();  // SIGINT: unwind (core/interrupt.h)
      servo.on_inner_tick(s, t);
      if (record_samples)
        run.samples.push_back({t.seconds(), s.angles(), s.velocity_rad_s(), s.torque_nm,
                               servo.reference(s, t.seconds())});
      ++ki;
    }
  }
  servo.advance_to(s, duration);
  run.final_q = s.angles();
  run.final_omega_rad_s = s.velocity_rad_s();
  return run;
}

}  // namespace skinsim::models
