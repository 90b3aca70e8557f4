#include <catch2/catch.hpp>

#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/walking/footsteps.hpp"

using namespace htamp;
using namespace htamp::walking;

namespace {
// Every consecutive pair of steps passes the step check, and the last two are squared up at the goal.
void require_valid_walk(const FootstepParams& p, const std::vector<Pose2>& route,
                        const FootstepResult& r) {
  INFO(r.failure);
  REQUIRE(r.ok());
  REQUIRE(r.steps.size() >= 2);
  const Footstep start_stance{r.steps[0].foot == Foot::left ? Foot::right : Foot::left,
                              foot_pose(p, r.steps[0].foot == Foot::left ? Foot::right : Foot::left,
                                        route.front())};
  CHECK(check_step(p, start_stance, r.steps[0]).empty());
  for (std::size_t i = 1; i < r.steps.size(); ++i) {
    INFO("step " << i);
    CHECK(r.steps[i].foot != r.steps[i - 1].foot);
    CHECK(check_step(p, r.steps[i - 1], r.steps[i]).empty());
  }
  const Pose2 goal = route.back();
  for (std::size_t i = r.steps.size() - 2; i < r.steps.size(); ++i) {
    const Pose2 expect = foot_pose(p, r.steps[i].foot, goal);
    CHECK(r.steps[i].pose.x == Approx(expect.x).margin(1e-9));
    CHECK(r.steps[i].pose.y == Approx(expect.y).margin(1e-9));
    CHECK(std::abs(angle_difference(r.steps[i].pose.yaw, expect.yaw)) < 1e-9);
  }
}
const auto always_clear = [](Foot, const Pose2&) { return true; };
}  // namespace

TEST_CASE("footsteps walk a straight route with alternating feet", "[walking][footsteps]") {
  FootstepParams p = drchubo::footstep_params();
  p.max_forward = 0.25;  // explicit: the count below does not follow the DRC-HUBO's step length
  const std::vector<Pose2> route{{0, 0, 0}, {2.0, 0, 0}};
  const auto r = plan_footsteps(route, p, always_clear);
  require_valid_walk(p, route, r);
  CHECK(r.steps.size() == 9);  // 8 increments of 0.25 m, then square up
}

TEST_CASE("footsteps sidestep, turn and walk backwards within limits", "[walking][footsteps]") {
  FootstepParams p = drchubo::footstep_params();
  SECTION("sidestep left leads with the left foot") {
    const std::vector<Pose2> route{{0, 0, 0}, {0, 0.55, 0}};
    const auto r = plan_footsteps(route, p, always_clear);
    require_valid_walk(p, route, r);
    CHECK(r.steps.front().foot == Foot::left);
  }
  SECTION("a polyline with turns across +-pi") {
    const std::vector<Pose2> route{{0, 0, 3.0}, {-1.0, 0.3, -3.0}, {-1.5, 1.5, 1.2}, {-1.4, 1.0, 1.2}};
    require_valid_walk(p, route, plan_footsteps(route, p, always_clear));
  }
}

TEST_CASE("a segment that turns while it translates is sized for its most sideways heading", "[walking][footsteps]") {
  const FootstepParams p = drchubo::footstep_params();  // 0.15 forward, 0.12 back, 0.025 sideways, 0.2 rad
  // 1 m along +x while the heading turns from 0 to pi: halfway the robot walks sideways, so the
  // segment takes 1 / 0.025 = 40 increments (in its start frame alone it looks like 16).
  const Pose2 a{0, 0, 0}, b{1.0, 0, pi - 1e-3};
  CHECK(centre_increments(a, b, p) == 40);
  CHECK(centre_increments(a, a, p) == 0);
  CHECK(centre_increments(a, {0, 0, 1.0}, p) == 5);                    // a turn on the spot: 1 / 0.2
  CHECK(centre_increments(a, {1.5, 0, 0}, p) == 10);                   // straight ahead
  CHECK(centre_increments(a, {-1.2, 0, 0}, p) == 10);                  // straight back
  CHECK(centre_increments({0, 0, pi / 2}, {0.5, 0, pi / 2}, p) == 20);  // sideways, heading across +-pi/2
  // The footstep planner takes exactly these increments (no re-densified retry): 40, then square up.
  const std::vector<Pose2> route{a, b};
  const auto r = plan_footsteps(route, p, always_clear);
  require_valid_walk(p, route, r);
  CHECK(r.steps.size() == 41);
}

TEST_CASE("only the segment whose steps break a limit is walked in more increments", "[walking][footsteps]") {
  const FootstepParams p = drchubo::footstep_params();
  // 1.5 m straight ahead, then 0.15 m while turning 0.875 rad: in its 6 increments the soles of the
  // turn meet, in 12 they do not (a turn from a plan of the blocks scenario).
  const Pose2 s1{0.616, 0.716, -2.449}, s2{0.707, 0.597, -1.574};
  const Pose2 s0{s1.x - 1.5 * std::cos(s1.yaw), s1.y - 1.5 * std::sin(s1.yaw), s1.yaw};
  REQUIRE(centre_increments(s0, s1, p) == 10);
  REQUIRE(centre_increments(s1, s2, p) == 6);
  const std::vector<Pose2> route{s0, s1, s2};
  const auto r = plan_footsteps(route, p, always_clear);
  require_valid_walk(p, route, r);
  CHECK(r.steps.size() == 23);  // 10 + 2 x 6, then square up; the whole route twice over took 33
}

TEST_CASE("a footprint that is not clear fails with its step named", "[walking][footsteps]") {
  FootstepParams p = drchubo::footstep_params();
  const std::vector<Pose2> route{{0, 0, 0}, {2.0, 0, 0}};
  const auto r = plan_footsteps(route, p, [](Foot, const Pose2& s) { return s.x < 1.0; });
  CHECK_FALSE(r.ok());
  CHECK(r.failure.find("footprint not clear") != std::string::npos);
}

TEST_CASE("the step check rejects crossed, overlapping and overlong steps", "[walking][footsteps]") {
  FootstepParams p = drchubo::footstep_params();
  const Footstep right{Foot::right, {0, 0, 0}};
  CHECK(check_step(p, right, {Foot::left, {0.1, 0.177, 0}}).empty());
  CHECK_FALSE(check_step(p, right, {Foot::left, {0.1, -0.177, 0}}).empty());  // crossed
  CHECK_FALSE(check_step(p, right, {Foot::left, {0.0, 0.10, 0}}).empty());    // too close
  CHECK_FALSE(check_step(p, right, {Foot::left, {0.8, 0.177, 0}}).empty());   // too long
  CHECK_FALSE(check_step(p, right, {Foot::right, {0.1, 0.177, 0}}).empty());  // same foot
  CHECK_FALSE(check_step(p, right, {Foot::left, {0.0, 0.177, 1.0}}).empty()); // over-turned
}
