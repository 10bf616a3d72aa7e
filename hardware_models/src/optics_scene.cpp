// The optics' immutable culling data of a world and the caller's scratch (see optics.h).
#include <utility>

#include "optics_culling.h"

namespace skinsim::hardware_models {
namespace {

// True when two convex parts are the same (every field, exactly).
bool same_part(const models::WorldPart& x, const models::WorldPart& y) {
  return x.obstacle_index == y.obstacle_index && x.part_index == y.part_index &&
         x.is_circle == y.is_circle && x.centre_m == y.centre_m && x.radius_m == y.radius_m &&
         x.outline == y.outline;
}

const models::ArmLink kLinks[2] = {models::ArmLink::kUpperArm, models::ArmLink::kForearm};

}  // namespace

OpticsScene::OpticsScene(const models::World& world) {
  auto impl = std::make_unique<Impl>();
  const auto& obstacles = world.params().obstacles;
  impl->parts = world.parts();
  impl->prisms.assign(impl->parts.size(), detail::Prism{});
  for (std::size_t i = 0; i < impl->parts.size(); ++i) {
    const models::WorldPart& part = impl->parts[i];
    impl->depths_m.push_back(obstacles[static_cast<std::size_t>(part.obstacle_index)].depth_m);
    const double half_depth = 0.5 * impl->depths_m.back();
    if (part.is_circle) {  // the circumscribed square
      const Eigen::Vector2d c = part.centre_m;
      const double r = part.radius_m;
      const Eigen::Vector2d sq[4] = {c + Eigen::Vector2d(-r, -r), c + Eigen::Vector2d(r, -r),
                                     c + Eigen::Vector2d(r, r), c + Eigen::Vector2d(-r, r)};
      detail::prism_from_outline(sq, half_depth, impl->prisms[i]);
    } else {
      detail::prism_from_outline(part.outline, half_depth, impl->prisms[i]);
    }
    impl->bounds.push_back(detail::bounds(impl->prisms[i], detail::kCullMargin_m));
  }
  for (std::size_t l = 0; l < 2; ++l) {  // the links' sizes do not depend on the pose
    const models::LinkBox& box = world.arm_link(kLinks[l]);
    const double w = 0.5 * box.width_m;
    const Eigen::Vector2d rect[4] = {{0.0, -w}, {box.length_m, -w}, {box.length_m, w}, {0.0, w}};
    detail::prism_from_outline(rect, 0.5 * models::kLinkThickness_m, impl->link_prisms[l]);
    impl->link_length_m[l] = box.length_m;
    impl->link_width_m[l] = box.width_m;
  }
  impl_ = std::move(impl);
}

OpticsScene::~OpticsScene() = default;
OpticsScene::OpticsScene(OpticsScene&&) noexcept = default;
OpticsScene& OpticsScene::operator=(OpticsScene&&) noexcept = default;

bool OpticsScene::matches(const models::World& world) const {
  const auto& parts = world.parts();
  const auto& obstacles = world.params().obstacles;
  if (parts.size() != impl_->parts.size()) return false;
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (!same_part(parts[i], impl_->parts[i]) ||
        obstacles[static_cast<std::size_t>(parts[i].obstacle_index)].depth_m != impl_->depths_m[i])
      return false;
  for (std::size_t l = 0; l < 2; ++l) {
    const models::LinkBox& box = world.arm_link(kLinks[l]);
    if (box.length_m != impl_->link_length_m[l] || box.width_m != impl_->link_width_m[l])
      return false;
  }
  return true;
}

OpticsWorkspace::OpticsWorkspace() : impl_(std::make_unique<Impl>()) {}
OpticsWorkspace::~OpticsWorkspace() = default;
OpticsWorkspace::OpticsWorkspace(OpticsWorkspace&&) noexcept = default;
OpticsWorkspace& OpticsWorkspace::operator=(OpticsWorkspace&&) noexcept = default;

}  // namespace skinsim::hardware_models
