// RRT-connect on toy problems: a point in a maze, a planar arm, an impossible query.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "archetypes.hpp"
#include "htamp/planning/motion_validator.hpp"
#include "htamp/planning/nn/kd_tree.hpp"
#include "htamp/planning/path.hpp"
#include "htamp/planning/rrt/rrt_connect.hpp"
#include "htamp/planning/spaces/se2_space.hpp"
#include "toy_problems.hpp"

#include "support/allocation_counter.hpp"  // the Data-reuse test counts allocations

using namespace htamp;
using namespace htamp::plan;

namespace {

// Every state of the path densified to a tenth of the resolution passes the exact checker.
template <class Space, class Checker>
bool dense_valid(const Space& space, const std::vector<typename Space::State>& path,
                 Checker exact, double step) {
  for (const auto& s : densify(space, path, step))
    if (!exact(s)) return false;
  return true;
}

constexpr double maze_res = 0.05;

}  // namespace

TEST_CASE("RRT-connect solves the maze; the path is valid when re-checked densely", "[planning][rrt]") {
  const auto space = toy::maze_space();
  DiscreteMotionValidator validator(space, toy::maze_checker(maze_res), maze_res);
  RrtConnect planner(space, validator, RrtConnectParams{1.0});
  const toy::Point::State from(1, 1), to(9, 1);
  REQUIRE_FALSE(validator.check_motion(from, to));  // not trivial
  const toy::PointChecker exact{toy::maze_walls()};
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    const auto path = planner.plan(from, to, StopCondition::after_iterations(20000), rng);
    REQUIRE(path);
    CHECK(path->front() == from);
    CHECK(path->back() == to);  // exact solutions only
    CHECK(dense_valid(space, *path, exact, maze_res / 10));
    for (std::size_t i = 1; i < path->size(); ++i)
      CHECK(space.distance((*path)[i - 1], (*path)[i]) <= 1.0 + 1e-9);  // range respected
    const PlanResult& st = planner.last_result();
    CHECK(st.solved());
    CHECK(st.iterations > 0);
    CHECK(st.state_checks > 0);
    CHECK(st.start_tree_size + st.goal_tree_size >= path->size());
  }
}

TEST_CASE("RRT-connect plans a planar 3-link arm around boxes", "[planning][rrt]") {
  const auto space = toy::arm_space();
  const double arm_res = 0.02;
  DiscreteMotionValidator validator(space, toy::arm_checker(arm_res), arm_res);
  RrtConnect planner(space, validator);
  const toy::Joint3::State from(-0.8, 0, 0), to(2.2, 0, 0);
  REQUIRE(validator.is_valid(from));
  REQUIRE(validator.is_valid(to));
  REQUIRE_FALSE(validator.check_motion(from, to));
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Rng rng(seed);
    const auto path = planner.plan(from, to, StopCondition::after_iterations(50000), rng);
    REQUIRE(path);
    CHECK(path->front() == from);
    CHECK(path->back() == to);
    CHECK(dense_valid(space, *path, toy::arm_exact_checker(), arm_res / 10));
  }
}

TEST_CASE("an impossible query ends at the stop condition with no path", "[planning][rrt]") {
  const auto space = toy::maze_space();
  DiscreteMotionValidator validator(space, toy::closed_maze_checker(maze_res), maze_res);
  RrtConnect planner(space, validator, RrtConnectParams{1.0});
  Rng rng(3);
  const toy::Point::State from(1, 1), to(9, 5);
  REQUIRE(validator.is_valid(to));
  CHECK_FALSE(planner.plan(from, to, StopCondition::after_iterations(3000), rng));
  CHECK(planner.last_result().status == Status::Stopped);
  CHECK(planner.last_result().iterations == 3000);

  // Cancelled before it starts: no iterations at all.
  std::atomic<bool> cancel{true};
  CHECK_FALSE(planner.plan(from, to, StopCondition().set_cancel_flag(&cancel), rng));
  CHECK(planner.last_result().iterations == 0);
  CHECK(planner.last_result().status == Status::Cancelled);
  // A time limit that has already passed stops it too.
  CHECK_FALSE(planner.plan(from, to, StopCondition::after_seconds(0.0), rng));
  CHECK(planner.last_result().status == Status::Stopped);

  // Invalid endpoints are reported as such.
  CHECK_FALSE(planner.plan(toy::Point::State(2.5, 1), to, StopCondition::after_iterations(10), rng));
  CHECK(planner.last_result().status == Status::InvalidStart);
  CHECK_FALSE(planner.plan(from, toy::Point::State(5, 5), StopCondition::after_iterations(10), rng));
  CHECK(planner.last_result().status == Status::InvalidGoal);
  CHECK_FALSE(planner.plan(from, toy::Point::State(11, 5), StopCondition::after_iterations(10), rng));
  CHECK(planner.last_result().status == Status::InvalidGoal);
}

TEST_CASE("the same seed gives the same path; kd-tree and linear scan agree", "[planning][rrt]") {
  const auto space = toy::maze_space();
  DiscreteMotionValidator validator(space, toy::maze_checker(maze_res), maze_res);
  RrtConnect linear(space, validator, RrtConnectParams{1.0});
  RrtConnect<toy::Point, decltype(validator), KdTreeNearest<toy::Point>> kd(space, validator,
                                                                            RrtConnectParams{1.0});
  const toy::Point::State from(1, 1), to(9, 9);
  const auto stop = StopCondition::after_iterations(20000);
  Rng r1(42), r2(42), r3(42), r4(43);
  const auto p1 = linear.plan(from, to, stop, r1);
  const auto p2 = linear.plan(from, to, stop, r2);
  const auto p3 = kd.plan(from, to, stop, r3);
  const auto p4 = linear.plan(from, to, stop, r4);
  REQUIRE(p1);
  REQUIRE(p2);
  REQUIRE(p3);
  REQUIRE(p4);
  CHECK(*p1 == *p2);
  CHECK(*p1 == *p3);  // exact NN with the same tie rule: identical trees
  CHECK(*p1 != *p4);
}

TEST_CASE("RRT-connect in SE(2) with a wrapping yaw", "[planning][rrt]") {
  // A 0.6 x 0.2 bar (corners) that must turn to pass a 0.45 wide slot in a wall at x = 5.
  const SE2Space space(0, 10, 0, 4, 0.32);
  const double bar_res = 0.02;
  auto checker = [](const Pose2& p) {
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    for (double u : {-0.3, 0.0, 0.3})
      for (double v : {-0.1, 0.1}) {
        const double x = p.x + c * u - s * v, y = p.y + s * u + c * v;
        if (std::abs(x - 5) < 0.1 + 0.02 && (y < 1.8 || y > 2.25)) return false;
      }
    return true;
  };
  DiscreteMotionValidator validator(space, checker, bar_res);
  RrtConnect planner(space, validator);
  Rng rng(5);
  const auto path = planner.plan(Pose2{1, 2, pi / 2}, Pose2{9, 2, -pi + 0.2},
                                 StopCondition::after_iterations(50000), rng);
  REQUIRE(path);
  for (const Pose2& p : *path) CHECK(space.satisfies_bounds(p));
  CHECK(path->back() == (Pose2{9, 2, -pi + 0.2}));
}

TEST_CASE("RrtConnectData is reusable: repeated solves do not allocate after warm-up", "[planning][rrt]") {
  const auto space = toy::maze_space();
  DiscreteMotionValidator validator(space, toy::maze_checker(maze_res), maze_res);
  using Planner = RrtConnect<toy::Point, decltype(validator)>;
  Planner planner(space, validator, RrtConnectParams{1.0});
  Planner::Data data(space);
  Planner::Path path;
  const toy::Point::State from(1, 1), to(9, 9);
  std::vector<Planner::Path> first;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {  // warm-up
    Rng rng(seed);
    REQUIRE(planner.solve(from, to, StopCondition::after_iterations(20000), rng, data, path).solved());
    first.push_back(path);
  }
  const long before = htamp_test::allocations();
  bool same = true;
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    Rng rng(seed);
    planner.solve(from, to, StopCondition::after_iterations(20000), rng, data, path);
    same = same && path == first[seed];
  }
  CHECK(htamp_test::allocations() - before == 0);
  CHECK(same);  // reused data gives the results of fresh data
}

TEST_CASE("RRT-connect is generic: it runs on the circle archetype", "[planning][rrt]") {
  const archetype::CircleSpace space;
  DiscreteMotionValidator validator(space, [](const archetype::CircleSpace::State& s) {
    return std::abs(s.a) > 0.3;  // the arc around 0 is blocked: go the long way
  }, 0.01);
  RrtConnect planner(space, validator, RrtConnectParams{0.5});
  Rng rng(1);
  const auto path = planner.plan({-1.0}, {1.0}, StopCondition::after_iterations(1000), rng);
  REQUIRE(path);
  for (const auto& s : densify(space, *path, 0.001)) CHECK(std::abs(s.a) > 0.3);
}
