// The 80 sensor pairs of the skin (SYSTEM.md section 3) and their poses on the arm.
//
// Link frames (planar, x along the link, y = x rotated +90 deg, "upper" face = +y):
//   link 1 (upper arm): origin J1, x towards J2; the link spans s in [0, l1].
//   link 2 (forearm):   origin J2, x along the elbow->wrist line; spans s in [-tail, l2].
// Modules 0/1: upper arm upper/lower face; 2/3: forearm upper/lower face; 16 pairs each at
// s = s0 + (i + 1/2) L / 16 (pair 0 nearest the link's start), on the face (lateral
// +-(width/2 + standoff)), facing the face normal. Module 4: pairs 0-7 fanned over
// tip_fan_span_deg around the wrist end (normal at angle -span/2 + (k + 1/2) span/8 from
// the +x axis), on the end face at lateral (width/2 - gap/2) sin(angle); pairs 8-15 the
// same around the rear tip of the extended elbow (angles + 180 deg).
// In each pair the LED and the phototransistor sit side by side on the mounting surface,
// led_detector_gap_m apart along its tangent t (side faces: t = normal rotated -90 deg;
// end faces: t = the end face's normal rotated -90 deg, so both parts stay on the end
// face): LED at site - t gap/2, detector at site + t gap/2; both face the pair's normal.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "skinsim/hardware_models/hardware_params.h"
#include "skinsim/models/arm_kinematics.h"
#include "skinsim/models/arm_params.h"

namespace skinsim::hardware_models {

enum class Face { kUpper, kLower, kWrist, kTail };
// "upper", "lower", "wrist", "tail".
const char* face_name(Face f);

// One pair in its link frame.
struct PairSite {
  int index = 0;  // module * pairs_per_module + pair
  int module = 0;
  int pair = 0;
  int link = 1;  // 1 upper arm, 2 forearm
  Face face = Face::kUpper;
  double s_m = 0;                      // along the link axis from the link frame's origin
  double lateral_m = 0;                // along the link frame's y
  Eigen::Vector2d normal_link{0, 1};   // unit, link frame
  Eigen::Vector2d tangent_link{1, 0};  // unit, along the mounting surface (LED -> detector)
};

// A point with a facing direction in the world (z = 0 plane).
struct OrientedPoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();
};

// World pose of one pair at a joint configuration.
struct PairPose {
  int index = 0;
  OrientedPoint site;  // midpoint between LED and detector
  OrientedPoint led;
  OrientedPoint detector;
};

// The immutable layout. Construction validates the parameters (InputError).
class SkinLayout {
 public:
  SkinLayout(const SkinLayoutParams& p, const models::ArmGeometryParams& arm);

  const std::vector<PairSite>& sites() const { return sites_; }
  const PairSite& site(int module, int pair) const;
  int modules() const { return p_.modules; }
  int pairs_per_module() const { return p_.pairs_per_module; }
  int size() const { return static_cast<int>(sites_.size()); }
  // Distance between neighbouring pairs along a face of `link`.
  double face_spacing_m(int link) const;
  // Extent [s0, s1] of `link` in its frame, and its width (with the standoff: 2 * half).
  double link_s0_m(int link) const;
  double link_s1_m(int link) const;
  double link_half_width_m(int link) const;
  double beam_half_angle_rad() const { return half_angle_rad_; }
  const SkinLayoutParams& params() const { return p_; }

  // World pose of pair `index` at `q`; `kin` must be built from the same arm geometry.
  PairPose pose(const models::ArmKinematics& kin, const models::JointAngles& q, int index) const;
  // The links' axes and the elbow at one q, for several poses at that q.
  struct LinkFrames {
    Eigen::Vector2d upper_axis, fore_axis, elbow;
  };
  static LinkFrames frames(const models::ArmKinematics& kin, const models::JointAngles& q);
  // The same pose as pose(kin, q, index), from frames(kin, q).
  PairPose pose(const LinkFrames& frames, int index) const;
  // All poses at `q`, in index order.
  std::vector<PairPose> poses(const models::ArmKinematics& kin, const models::JointAngles& q) const;

 private:
  SkinLayoutParams p_;
  models::ArmGeometryParams arm_;
  double half_angle_rad_;
  std::vector<PairSite> sites_;
};

}  // namespace skinsim::hardware_models
