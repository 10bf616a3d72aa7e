// Optical-scale calibration and the Fig. 5 bench (see optics_calibration.h).
#include "skinsim/hardware_models/optics_calibration.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/hardware_models/adc.h"

namespace skinsim::hardware_models {
namespace {

// The bench sits this high above the shoulder, out of the arm's reach.
constexpr double kBenchHeight_m = 3.0;
constexpr double kTargetThickness_m = 1e-3;

const ModuleParams& module_params(const HardwareParams& hw, int module) {
  if (module < 0 || module >= static_cast<int>(hw.modules.size()))
    throw InputError("no module " + std::to_string(module) + " in hardware.modules");
  return hw.modules[static_cast<std::size_t>(module)];
}

BenchTarget calibration_target(const OpticsParams& o, double distance_in) {
  return {units::in_to_m(distance_in), units::in_to_m(o.calibration_size_in), o.calibration_albedo,
          0.0, false};
}

}  // namespace

Coupling bench_coupling(const Optics& optics, const SkinLayoutParams& layout,
                        const BenchTarget& t) {
  if (!(t.distance_m > 0.0) || !(t.size_m > 0.0) || t.albedo < 0.0 || t.albedo > 1.0 ||
      !(std::fabs(t.tilt_deg) < 89.0))
    throw InputError(
        "bench target needs distance > 0, size > 0, albedo in [0, 1], |tilt| < 89 deg");
  const double tilt = units::deg_to_rad(t.tilt_deg);
  models::ObstacleParams ob;
  ob.name = "bench_target";
  ob.shape = models::ObstacleShape::kBox;
  ob.x_m = t.distance_m + 0.5 * kTargetThickness_m / std::cos(tilt);
  ob.y_m = kBenchHeight_m;
  ob.angle_deg = t.tilt_deg;
  ob.size_x_m = kTargetThickness_m;
  ob.size_y_m = t.size_m;
  ob.depth_m = t.size_m;
  ob.albedo = t.albedo;
  ob.specular = t.specular;
  models::WorldParams wp;
  wp.obstacles.push_back(ob);
  const models::World world(wp, models::ArmGeometryParams{});
  const double h = 0.5 * layout.led_detector_gap_m;
  const OrientedPoint led{{0.0, kBenchHeight_m - h, 0.0}, Eigen::Vector3d::UnitX()};
  const OrientedPoint det{{0.0, kBenchHeight_m + h, 0.0}, Eigen::Vector3d::UnitX()};
  return optics.coupling(world, led, det, models::kRayObstacles, false);
}

std::vector<double> range_table_distances_m() {
  std::vector<double> d;
  for (int k = 2; k <= 64; ++k) d.push_back(units::in_to_m(0.125 * k));
  return d;
}

OpticsCalibration calibrate_optical_scale(const HardwareParams& hw, const ModuleParams& mp,
                                          const Optics& optics) {
  const OpticsParams& o = hw.optics;
  if (!(o.detection_distance_in > 0 && o.nominal_distance_in > 0 && o.calibration_size_in > 0))
    throw InputError("optics calibration distances and size must be > 0");
  OpticsCalibration c;
  c.calibration_coupling_per_m2 =
      bench_coupling(optics, hw.layout, calibration_target(o, o.detection_distance_in)).total();
  c.nominal_coupling_per_m2 =
      bench_coupling(optics, hw.layout, calibration_target(o, o.nominal_distance_in)).total();
  if (!(c.calibration_coupling_per_m2 > 0.0))
    throw InputError("optics calibration: the calibration target returns no light");
  // The lock threshold and the 3 V level are defined under the scenario's ambient light,
  // the same ambient the response bench and the co-simulation run with.
  ReceiverParams rp = hw.receiver;
  rp.calibration_ambient_a = o.ambient_dc_a;
  c.lock_threshold_a = lock_threshold_photocurrent_a(rp, mp);
  c.responsivity_calibrated = o.responsivity_a == 0.0;
  // The scale is that of the reference LED current; the LED's own current scales its light.
  c.led_scale = led_light_scale(hw.receiver);
  c.responsivity_a = (c.responsivity_calibrated ? c.lock_threshold_a / c.calibration_coupling_per_m2
                                                : o.responsivity_a) *
                     c.led_scale;
  c.nominal_photocurrent_a = c.responsivity_a * c.nominal_coupling_per_m2;
  c.receiver = rp;
  c.receiver.nominal_photocurrent_a = c.nominal_photocurrent_a;
  c.gain_calibrated = hw.receiver.out_gain == 0.0;
  c.out_gain = c.gain_calibrated ? calibrate_output_gain(rp, c.nominal_photocurrent_a, mp)
                                 : hw.receiver.out_gain;
  c.receiver.out_gain = c.out_gain;
  return c;
}

double range_table_top_a(const HardwareParams& hw, const OpticsCalibration& cal,
                         const Optics& optics) {
  double top = 0;
  for (double d : range_table_distances_m()) {
    BenchTarget t = calibration_target(hw.optics, 1.0);
    t.distance_m = d;
    t.albedo = 1.0;  // light is proportional to albedo; the analyses scale the table to 1
    top = std::max(top, cal.responsivity_a * bench_coupling(optics, hw.layout, t).total());
  }
  return top;
}

std::vector<ResponseRow> range_table(const HardwareParams& hw, const OpticsCalibration& cal,
                                     const ReceiverModel& receiver, const Optics& optics) {
  std::vector<BenchTarget> targets;
  for (double d : range_table_distances_m()) {
    BenchTarget t = calibration_target(hw.optics, 1.0);
    t.distance_m = d;
    targets.push_back(t);
  }
  return response_curve(hw, cal, receiver, targets, optics);
}

OpticsCalibration calibrate_optics(const HardwareParams& hw, int module, Fidelity fidelity,
                                   std::uint64_t seed) {
  const Optics optics(hw.optics, hw.layout, seed);
  const ModuleParams& mp = module_params(hw, module);
  OpticsCalibration c = calibrate_optical_scale(hw, mp, optics);
  c.range_table = range_table(
      hw, c, compile_receiver(c.receiver, mp, fidelity, 0, range_table_top_a(hw, c, optics)),
      optics);
  return c;
}

std::vector<ResponseRow> response_curve(const HardwareParams& hw, const OpticsCalibration& cal,
                                        const ReceiverModel& receiver,
                                        const std::vector<BenchTarget>& targets,
                                        const Optics& optics) {
  const Adc adc(hw.adc);
  std::vector<ResponseRow> rows;
  for (const BenchTarget& t : targets) {
    ResponseRow r;
    r.distance_m = t.distance_m;
    r.photocurrent_a = cal.responsivity_a * bench_coupling(optics, hw.layout, t).total();
    // The same input the co-simulation gives the receiver: pulse plus the ambient light.
    const ReceiverInput in = receiver_input(hw.optics, r.photocurrent_a);
    r.vout_v = settled_analog_out_v(receiver, in);
    r.code = adc.code(r.vout_v);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace skinsim::hardware_models
