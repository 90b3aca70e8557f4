#include <catch2/catch.hpp>

#include <vector>

#include "htamp/humanoid/disc_reach.hpp"

using namespace htamp;

namespace {
// A 6 x 4 m room split at x = 0 by a wall with a doorway of `door` m centred on y = 0, closed by
// a field when `closed`.
std::vector<io::Rect2> wall_with_door(double door, bool closed) {
  const double half_wall = 0.5 * (4.0 - door);  // each wall piece, from the room's edge to the door
  std::vector<io::Rect2> out{io::footprint(Vector3(0.1, half_wall, 2.0), Pose2{0.0, 2.0 - 0.5 * half_wall, 0.0}),
                             io::footprint(Vector3(0.1, half_wall, 2.0), Pose2{0.0, -2.0 + 0.5 * half_wall, 0.0})};
  if (closed) out.push_back(io::footprint(Vector3(0.1, door, 2.0), Pose2{0.0, 0.0, 0.0}));
  return out;
}
const io::Room room{Vector2(-3.0, -2.0), Vector2(3.0, 2.0)};
}  // namespace

TEST_CASE("DiscReach refuses only stance pairs that no disc path joins", "[humanoid][routes]") {
  const double r = 0.3;
  const Pose2 west{-1.5, 0.3, 0.0}, east{1.5, -0.4, 2.0}, also_west{-2.2, -1.2, 1.0};
  SECTION("a door the disc fits through (by 1 cm) connects the rooms") {
    const humanoid::DiscReach reach(room, wall_with_door(2 * r + 0.01, false), r);
    CHECK(reach.may_connect(west, east));
    CHECK(reach.may_connect(east, west));
  }
  SECTION("a door a little narrower than the disc, closed, or no door at all: no path") {
    for (const auto& walls : {wall_with_door(2 * r - 0.12, false), wall_with_door(1.0, true), wall_with_door(0.0, false)}) {
      const humanoid::DiscReach reach(room, walls, r);
      CHECK_FALSE(reach.may_connect(west, east));
      CHECK_FALSE(reach.may_connect(east, west));
      CHECK(reach.may_connect(west, also_west));  // the same side stays connected
    }
  }
  SECTION("a room too narrow for the disc refuses nothing it cannot decide: the ends' own cells") {
    const humanoid::DiscReach reach(io::Room{Vector2(-3.0, -0.2), Vector2(3.0, 0.2)}, {}, r);
    CHECK(reach.may_connect(Pose2{-2.0, 0.0, 0.0}, Pose2{2.0, 0.0, 0.0}));  // both blocked: left to the planner
  }
}
