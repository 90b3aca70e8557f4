#include <catch2/catch.hpp>

#include <cmath>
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

TEST_CASE("DiscDistance: the disc's shortest path, straight in the open and round a box by its rounded corners",
          "[humanoid][routes]") {
  const double r = 0.3;
  SECTION("in the open: the straight line") {
    humanoid::DiscDistance d(room, {}, r);
    CHECK(d.shortest(Vector2(-2.0, -1.0), Vector2(2.0, 1.5)) == Approx(std::hypot(4.0, 2.5)));
  }
  SECTION("round a 1 m box: tangent, arc, the box's side grown by r, arc, tangent") {
    humanoid::DiscDistance d(room, {io::footprint(Vector3(1.0, 1.0, 1.0), Pose2{0.0, 0.0, 0.0})}, r);
    // From (-2, 0) to the corner circle about (-0.5, 0.5): tangent sqrt(|c - a|^2 - r^2), then the
    // arc up to the top of that circle, the top side (1 m), and the same on the far side.
    const double centre = std::hypot(1.5, 0.5), tangent = std::sqrt(centre * centre - r * r);
    const double leave = std::atan2(0.5, 1.5) + std::asin(r / centre);  // the tangent's direction
    const double exact = 2 * (tangent + r * leave) + 1.0;
    const double got = d.shortest(Vector2(-2.0, 0.0), Vector2(2.0, 0.0));
    CHECK(got >= exact - 1e-9);        // the 16-gon holds the rounded corners
    CHECK(got <= exact + 0.01);        // and is within a few mm of them
    // The same box turned by a quarter turn about its centre: the same path.
    humanoid::DiscDistance turned(room, {io::footprint(Vector3(1.0, 1.0, 1.0), Pose2{0.0, 0.0, pi / 2})}, r);
    CHECK(turned.shortest(Vector2(-2.0, 0.0), Vector2(2.0, 0.0)) == Approx(got).margin(1e-9));
    // Asked again (sight lines kept from the first query): the same answer.
    CHECK(d.shortest(Vector2(-2.0, 0.0), Vector2(2.0, 0.0)) == got);
  }
  SECTION("through a door the disc fits, and none where it does not") {
    humanoid::DiscDistance open(room, wall_with_door(2 * r + 0.05, false), r);
    const double through = open.shortest(Vector2(-1.5, 1.0), Vector2(1.5, 1.0));
    // Down to the door (the disc's centre within 2.5 cm of y = 0 there) and back up: some 3.6 m,
    // against 3 m straight through the wall.
    CHECK(through > 3.4);
    CHECK(through < 3.75);
    for (const auto& walls : {wall_with_door(2 * r - 0.05, false), wall_with_door(1.0, true)}) {
      humanoid::DiscDistance shut(room, walls, r);
      CHECK_FALSE(std::isfinite(shut.shortest(Vector2(-1.5, 1.0), Vector2(1.5, 1.0))));
    }
  }
  SECTION("an end inside a grown footprint: no path") {
    humanoid::DiscDistance d(room, {io::footprint(Vector3(1.0, 1.0, 1.0), Pose2{0.0, 0.0, 0.0})}, r);
    CHECK_FALSE(std::isfinite(d.shortest(Vector2(0.7, 0.0), Vector2(2.0, 0.0))));
  }
}
