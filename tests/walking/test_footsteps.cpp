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
  // The footstep planner sizes each of its increments for the headings that increment spans, not
  // the segment's worst: sideways only near the middle. Walking it at each heading's own rate
  // would take (2 / pi) / 0.025 = 25.5 increments; each increment is held to its worst heading, so
  // a few more, and fewer than the 40 that equal increments take.
  const std::vector<Pose2> route{a, b};
  const auto r = plan_footsteps(route, p, always_clear);
  require_valid_walk(p, route, r);
  CHECK(r.steps.size() - 1 >= 26);
  CHECK(r.steps.size() - 1 <= 30);
}

TEST_CASE("footsteps go past waypoints: a walk is not rounded up segment by segment", "[walking][footsteps]") {
  const FootstepParams p = drchubo::footstep_params();
  // 1 m ahead in ten straight pieces of 0.1 m: rounded up piece by piece that is 10 increments,
  // taken past the waypoints it is 1 / 0.15 = 6.7, so 7, then square up.
  std::vector<Pose2> route;
  for (int k = 0; k <= 10; ++k) route.push_back({0.1 * k, 0, 0});
  int rounded = 0;
  for (std::size_t k = 1; k < route.size(); ++k) rounded += centre_increments(route[k - 1], route[k], p);
  CHECK(rounded == 10);
  const auto r = plan_footsteps(route, p, always_clear);
  require_valid_walk(p, route, r);
  CHECK(r.steps.size() == 8);
  // A walk that ends in a turn on the spot turns in its last step: 1 m (7 increments), then a
  // quarter turn (8 on its own), part of it taken in the walk's last, short increment.
  const std::vector<Pose2> turned{{0, 0, 0}, {1.0, 0, 0}, {1.0, 0, 0.5 * pi}};
  const auto t = plan_footsteps(turned, p, always_clear);
  require_valid_walk(p, turned, t);
  CHECK(t.steps.size() <= 7 + 8 + 1);
  // Every centre is on the route: on the x axis heading 0, or at (1, 0).
  for (const Footstep& f : t.steps) {
    const Pose2 centre = f.pose * Pose2{0, f.foot == Foot::left ? -0.5 * p.stance_width : 0.5 * p.stance_width, 0};
    const bool on_walk = std::abs(centre.y) < 1e-9 && std::abs(centre.yaw) < 1e-9 && centre.x <= 1 + 1e-9;
    const bool on_turn = std::hypot(centre.x - 1, centre.y) < 1e-9;
    CHECK((on_walk || on_turn));
  }
}

TEST_CASE("a step whose soles would meet on a turn is taken shorter", "[walking][footsteps]") {
  const FootstepParams p = drchubo::footstep_params();
  // 0.15 m while turning 0.875 rad (a turn from a plan of the blocks scenario): in 6 equal
  // increments the soles meet.
  const Pose2 s1{0.616, 0.716, -2.449}, s2{0.707, 0.597, -1.574};
  REQUIRE(centre_increments(s1, s2, p) == 6);
  bool meet = false;
  Footstep stance{Foot::left, foot_pose(p, Foot::left, s1)};
  for (int j = 1; j <= 6; ++j) {
    const double f = j / 6.0;
    const Pose2 c{s1.x + f * (s2.x - s1.x), s1.y + f * (s2.y - s1.y), s1.yaw + f * angle_difference(s1.yaw, s2.yaw)};
    const Foot swing = stance.foot == Foot::left ? Foot::right : Foot::left;
    const Footstep step{swing, foot_pose(p, swing, c)};
    meet = meet || check_step(p, stance, step) == "soles overlap";
    stance = step;
  }
  REQUIRE(meet);
  // The steps that would meet are taken half as far: 7 increments (12 when the whole segment was
  // walked again in twice as many), then square up.
  const std::vector<Pose2> turn{s1, s2};
  const auto r = plan_footsteps(turn, p, always_clear);
  require_valid_walk(p, turn, r);
  CHECK(r.steps.size() == 8);
  // After 1.5 m straight ahead: 10 increments, and the turn begun in the walk's last step.
  const Pose2 s0{s1.x - 1.5 * std::cos(s1.yaw), s1.y - 1.5 * std::sin(s1.yaw), s1.yaw};
  REQUIRE(centre_increments(s0, s1, p) == 10);
  const std::vector<Pose2> route{s0, s1, s2};
  const auto w = plan_footsteps(route, p, always_clear);
  require_valid_walk(p, route, w);
  CHECK(w.steps.size() <= 10 + 7 + 1);
}

TEST_CASE("a footprint that is not clear fails with its step named", "[walking][footsteps]") {
  FootstepParams p = drchubo::footstep_params();
  const std::vector<Pose2> route{{0, 0, 0}, {2.0, 0, 0}};
  const auto r = plan_footsteps(route, p, [](Foot, const Pose2& s) { return s.x < 1.0; });
  CHECK_FALSE(r.ok());
  CHECK(r.failure.find("footprint not clear") != std::string::npos);
}

TEST_CASE("a route with a pose that is not a number fails and does not hang", "[walking][footsteps]") {
  const FootstepParams p = drchubo::footstep_params();
  const std::vector<Pose2> route{{0, 0, 0}, {std::nan(""), 0, 0}, {1.0, 0, 0}};
  const auto r = plan_footsteps(route, p, always_clear);
  CHECK_FALSE(r.ok());
  CHECK(r.failure.find("footstep 0") == 0);  // named, as every failure is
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
