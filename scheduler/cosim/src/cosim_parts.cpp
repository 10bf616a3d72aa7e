// The plant-side parts of the co-simulation: costs, the arm, the skin's optics and receivers,
// and the data the controller is given (sensor map, range table).
#include "cosim_parts.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <numbers>

#include "skinsim/core/error.h"
#include "skinsim/core/units.h"
#include "skinsim/scheduler/compiled_model.h"

namespace skinsim::scheduler::cosim {

namespace hw = hardware_models;

CostSampler::CostSampler(const hw::CostModel& model, scenario::CostMode mode, Rng rng)
    : model_(model), mode_(mode), rng_(rng) {}

const hw::OpCost& CostSampler::cost(std::string_view op) {
  const auto addr = reinterpret_cast<std::uintptr_t>(op.data());
  const std::size_t home = (addr >> 3) % known_.size();
  // Open addressing: from the address's home slot on to the first empty one.
  std::size_t slot = home;
  for (std::size_t probe = 0; probe < known_.size(); ++probe) {
    const Known& k = known_[slot];
    if (k.data == 0) break;
    if (k.data == addr && std::string_view(k.name) == op) return k.cost;
    slot = (slot + 1) % known_.size();
  }
  // New: into that empty slot, or (all taken: not with a sampler's few literals) the home one.
  if (known_[slot].data != 0) slot = home;
  known_[slot] = {addr, std::string(op), model_.cost(op)};
  return known_[slot].cost;
}

SimTime CostSampler::operator()(std::string_view op) {
  const hw::OpCost& c = cost(op);
  const std::int64_t lo = c.best.count_ns(), hi = c.worst.count_ns();
  switch (mode_) {
    case scenario::CostMode::kBest:
      return c.best;
    case scenario::CostMode::kWorst:
      return c.worst;
    case scenario::CostMode::kNominal:
      return SimTime::ns(lo + (hi - lo) / 2);
    case scenario::CostMode::kRandom:
      break;
  }
  return SimTime::ns(
      lo + static_cast<std::int64_t>(rng_.below(static_cast<std::uint64_t>(hi - lo) + 1)));
}

ArmPlant::ArmPlant(const models::ArmParams& params, const models::JointAngles& q0, int rk4_substeps)
    : servo_(rk4_substeps > 0 ? models::PumaServo::with_fixed_step(params, rk4_substeps)
                              : models::PumaServo(params)),
      state_(servo_.make_state(q0, 0.0)) {}

// Integrates the arm up to the kernel's time if it is behind.
// A non-finite state ends the run as a numerical failure here, before any geometry sees it.
models::PumaServoState& ArmPlant::synced() const {
  if (state_.time_s() < t_.seconds()) {
    servo_.advance_to(state_, t_);
    const models::JointAngles q = state_.angles();
    const Eigen::Vector2d w = state_.velocity_rad_s();
    if (!std::isfinite(q.theta1_rad) || !std::isfinite(q.theta2_rad) || !w.allFinite())
      throw NumericalError("arm", t_.seconds(),
                           "the joint state is not finite (theta " + std::to_string(q.theta1_rad) +
                               ", " + std::to_string(q.theta2_rad) + " rad, omega " +
                               std::to_string(w.x()) + ", " + std::to_string(w.y()) +
                               " rad/s): the dynamics or servo parameters diverge");
  }
  return state_;
}

SkinOptics::SkinOptics(const scenario::Scenario& sc, const CompiledModel& model)
    : optics_params_(sc.hardware.optics),
      layout_(sc.hardware.layout, sc.arm.geometry),
      optics_(model.hardware->optics),
      scene_(&model.scene),
      kin_(sc.arm.geometry),
      world_(sc.world, sc.arm.geometry),
      responsivity_a_(model.hardware->calibration.responsivity_a),
      lever_m_(units::in_to_m(sc.hardware.optics.detection_distance_in)),
      last_(static_cast<std::size_t>(sc.hardware.layout.modules)),
      last_foreign_(last_.size(), std::vector<LastForeign>(last_.size())),
      foreign_a_(last_.size(), std::vector<double>(last_.size(), 0.0)) {}

void SkinOptics::set_world(const models::WorldParams& world, const models::ArmGeometryParams& arm) {
  world_ = models::World(world, arm);
  own_scene_ = std::make_unique<hw::OpticsScene>(world_);
  scene_ = own_scene_.get();
  for (Last& l : last_) l = Last{};
  for (auto& row : last_foreign_)
    for (LastForeign& l : row) l = LastForeign{};
}

double SkinOptics::photocurrent_a(int module, int pair, const models::JointAngles& q) {
  return photocurrent_if_moved(module, pair, q, 0.0);
}

double SkinOptics::photocurrent_if_moved(int module, int pair, const models::JointAngles& q,
                                         double reuse_below_m) {
  const int index = module * layout_.pairs_per_module() + pair;
  const hw::PairPose pose = pose_at(q, index);
  Last& last = last_.at(static_cast<std::size_t>(module));
  if (reuse_below_m > 0.0 && last.pair == pair) {
    const double moved =
        std::max((pose.led.position - last.pose.led.position).norm(),
                 (pose.detector.position - last.pose.detector.position).norm()) +
        lever_m_ * (pose.led.normal - last.pose.led.normal).norm();  // chord ~ angle
    if (moved < reuse_below_m) {
      ++reuses_;
      return last.photocurrent_a;
    }
  }
  ++evaluations_;
  last = {pair, pose, evaluate(pose, q)};
  return last.photocurrent_a;
}

double SkinOptics::exact_photocurrent_a(int module, int pair, const models::JointAngles& q) {
  return evaluate(pose_at(q, module * layout_.pairs_per_module() + pair), q);
}

const hw::SkinLayout::LinkFrames& SkinOptics::frames_at(const models::JointAngles& q) {
  // Bitwise, so that -0.0 and 0.0 (equal, different sines) are not confused.
  const auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v); };
  if (!frames_valid_ || bits(frames_q_.theta1_rad) != bits(q.theta1_rad) ||
      bits(frames_q_.theta2_rad) != bits(q.theta2_rad)) {
    frames_ = hw::SkinLayout::frames(kin_, q);
    frames_q_ = q;
    frames_valid_ = true;
  }
  return frames_;
}

double SkinOptics::evaluate(const hw::PairPose& pose, const models::JointAngles& q) {
  if (!(world_.arm_pose().theta1_rad == q.theta1_rad &&
        world_.arm_pose().theta2_rad == q.theta2_rad))
    world_.set_arm_pose(q);
  // Own-pair light via obstacles and the links; no direct path to its own detector.
  const hw::Coupling c = optics_.coupling(world_, *scene_, workspace_, pose.led, pose.detector,
                                          models::kRayAll, false);
  return responsivity_a_ * c.total();
}

namespace {
// Angle of a unit vector in (-pi, pi].
double angle_of(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }
// Wraps an angle to (-pi, pi].
double wrap_pi(double a) {
  a = std::remainder(a, 2 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2 * std::numbers::pi : a;
}
}  // namespace

controller::SensorMap sensor_map_from_layout(const hw::SkinLayout& layout) {
  using controller::SiteLink;
  controller::SensorMap map;
  for (const hw::PairSite& s : layout.sites()) {
    controller::SensorSite site;
    const double psi = angle_of(s.normal_link);  // relative to the link frame's +x
    if (s.link == 1) {
      site = {SiteLink::kUpperArm, s.s_m, psi};
    } else if (s.face == hw::Face::kWrist) {
      site = {SiteLink::kWristTip, s.s_m, psi};
    } else if (s.face == hw::Face::kTail) {
      site = {SiteLink::kElbowTip, -s.s_m, wrap_pi(psi - std::numbers::pi)};
    } else if (s.s_m >= 0) {
      site = {SiteLink::kForearm, s.s_m, psi};
    } else {
      site = {SiteLink::kForearmTail, -s.s_m, wrap_pi(psi - std::numbers::pi)};
    }
    // The lateral offset is measured on the ccw side of the part's outward direction,
    // which for the tail and the elbow tip is the reverse of the link frame's +x.
    const bool reversed = site.link == SiteLink::kElbowTip || site.link == SiteLink::kForearmTail;
    site.lateral_m = reversed ? -s.lateral_m : s.lateral_m;
    map.push_back(site);
  }
  return map;
}

controller::RangeCalibration range_calibration_from(const hw::OpticsCalibration& cal,
                                                    const controller::SensconParams& p,
                                                    double detect_distance_m) {
  if (!p.calibration_code.empty())  // the scenario gives the engineers' own table
    return controller::RangeCalibration(p);
  // The table is by increasing distance. Close in, the signal falls again (the LED and the
  // detector stop seeing a common spot), so only the part beyond the strongest response is
  // a usable, monotone range table.
  std::size_t strongest = 0;
  for (std::size_t i = 0; i < cal.range_table.size(); ++i)
    if (cal.range_table[i].code < cal.range_table[strongest].code) strongest = i;
  std::vector<double> codes, distances;
  for (std::size_t i = strongest; i < cal.range_table.size(); ++i) {
    const auto& row = cal.range_table[i];
    if (!codes.empty() && row.code <= codes.back()) continue;
    codes.push_back(row.code);
    distances.push_back(row.distance_m);
  }
  if (codes.size() < 2)
    throw InputError(
        "range calibration: the white-paper response gives fewer than two distinct "
        "ADC codes; check the receiver and optics parameters");
  return controller::RangeCalibration(codes, distances, p.detect_code_threshold, detect_distance_m);
}

}  // namespace skinsim::scheduler::cosim
