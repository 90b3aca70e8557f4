#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/core/angles.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/humanoid/robot_ref.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/io/scenario_file.hpp"
#include "instances.hpp"
#include "support/drchubo.hpp"

using namespace htamp;

// The swap scenario's doorway between the west and the east rooms (the gap between the walls
// wall_mid_south and wall_mid_north) is narrower than the walking volume is wide, wider than it
// is deep: walking forward is preferred everywhere else, but through it the robot sidesteps. Every
// walk that passes it does so with its heading across the direction it travels, no walk follows a
// walk, and the plan validates.
TEST_CASE("swap: the walker sidesteps through its doorway, and the plan validates", "[humanoid][plan]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/swap.json");
  double door_x = 0, door_lo = 0, door_hi = 0;
  int walls = 0;
  for (const io::ObstacleSpec& o : sc.obstacles) {
    if (o.name == "wall_mid_south") door_lo = o.pose.y + 0.5 * o.size.y(), door_x = o.pose.x, ++walls;
    if (o.name == "wall_mid_north") door_hi = o.pose.y - 0.5 * o.size.y(), ++walls;
  }
  REQUIRE(walls == 2);
  REQUIRE(door_hi > door_lo);
  humanoid::PlannerOptions options;
  options.seed = 1;
  options.time_limit = 400.0;  // a bound for sanitizer builds, not a figure
  const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, options);
  INFO("reason: " << out.plan.reason);
  REQUIRE(out.solved());
  int crossings = 0;
  for (std::size_t i = 0; i < out.plan.actions.size(); ++i) {
    const std::vector<Pose2>* route = io::route_of(out.plan.actions[i]);
    if (!route) continue;
    CHECK(!(i > 0 && io::route_of(out.plan.actions[i - 1])));  // no walk follows a walk
    for (std::size_t k = 1; k < route->size(); ++k) {
      const Pose2& a = (*route)[k - 1];
      const Pose2& b = (*route)[k];
      if ((a.x < door_x) == (b.x < door_x)) continue;
      const double t = (door_x - a.x) / (b.x - a.x);
      const double y = a.y + t * (b.y - a.y);
      if (y < door_lo || y > door_hi) continue;
      ++crossings;
      const double travel = std::atan2(b.y - a.y, b.x - a.x);
      INFO("action " << i << " crosses the doorway at y " << y << ", heading " << a.yaw << ", travelling " << travel);
      CHECK(std::abs(std::abs(wrap_angle(a.yaw - travel)) - 0.5 * pi) < 0.35);
    }
  }
  CHECK(crossings >= 2);  // there and back at least
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(test::drchubo_robot(), sc, out.plan);
  for (const auto& v : report.violations) UNSCOPED_INFO(v.describe());
  CHECK(report.valid());
}
