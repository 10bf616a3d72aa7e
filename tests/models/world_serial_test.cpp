// World::serial is the key of the optics' per-thread culling cache: it must differ between
// any two worlds alive at once (separately built, copied, assigned) and stay fixed for a
// world's life (poses change nothing, a move carries it along).
#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

#include "skinsim/models/world.h"

namespace skinsim::models {

TEST(WorldSerial, DiffersBetweenWorldsAndStaysForOneWorld) {
  WorldParams wp;
  ObstacleParams box;
  box.shape = "box";
  box.size_x_m = box.size_y_m = 0.1;
  wp.obstacles.push_back(box);
  std::vector<World> worlds;
  worlds.reserve(4);
  worlds.emplace_back(wp, ArmGeometryParams{});
  worlds.emplace_back(wp, ArmGeometryParams{});  // same content, built separately
  worlds.push_back(worlds[0]);                   // a copy
  World assigned(WorldParams{}, ArmGeometryParams{});
  const std::uint64_t before = assigned.serial();
  assigned = worlds[1];
  EXPECT_NE(assigned.serial(), before);  // its parts changed
  std::set<std::uint64_t> serials{assigned.serial()};
  for (const World& w : worlds) serials.insert(w.serial());
  EXPECT_EQ(serials.size(), 4u);

  const std::uint64_t s = worlds[0].serial();
  worlds[0].set_arm_pose({0.7, -0.4});
  EXPECT_EQ(worlds[0].serial(), s);
  World moved(std::move(worlds[0]));
  EXPECT_EQ(moved.serial(), s);
}

}  // namespace skinsim::models
