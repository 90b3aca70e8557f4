// State spaces (metric and interpolation axioms), nearest neighbours, the motion validator.
#include <catch2/catch.hpp>

#include <algorithm>
#include <mutex>
#include <vector>

#include "archetypes.hpp"
#include "htamp/planning/motion_validator.hpp"
#include "htamp/planning/nn/kd_tree.hpp"
#include "htamp/planning/nn/linear.hpp"
#include "htamp/planning/path.hpp"
#include "htamp/planning/spaces/real_vector_space.hpp"
#include "htamp/planning/spaces/se2_space.hpp"

using namespace htamp;
using namespace htamp::plan;

namespace {

// Law-based checks for any state_space model, on random states.
template <state_space Space>
void check_space_axioms(const Space& space, std::uint64_t seed) {
  Rng rng(seed);
  using State = typename Space::State;
  State a{}, b{}, c{}, m{};
  for (int k = 0; k < 500; ++k) {
    space.sample_uniform(rng, a);
    space.sample_uniform(rng, b);
    space.sample_uniform(rng, c);
    REQUIRE(space.satisfies_bounds(a));
    const double ab = space.distance(a, b), ba = space.distance(b, a);
    CHECK(ab >= 0);
    CHECK(space.distance(a, a) == Approx(0).margin(1e-12));
    CHECK(ab == Approx(ba).margin(1e-12));
    CHECK(space.distance(a, c) <= ab + space.distance(b, c) + 1e-9);
    CHECK(ab <= space.maximum_extent() + 1e-9);
    // interpolation: endpoints, and distance along the geodesic is proportional to t
    space.interpolate(a, b, 0.0, m);
    CHECK(space.distance(m, a) == Approx(0).margin(1e-12));
    space.interpolate(a, b, 1.0, m);
    CHECK(m == b);
    const double t = uniform01(rng);
    space.interpolate(a, b, t, m);
    CHECK(space.satisfies_bounds(m));
    CHECK(space.distance(a, m) == Approx(t * ab).margin(1e-9));
    CHECK(space.distance(m, b) == Approx((1 - t) * ab).margin(1e-9));
    // enforce_bounds leaves valid states alone
    State e = a;
    space.enforce_bounds(e);
    CHECK(e == a);
  }
  // same seed, same samples
  Rng r1(seed), r2(seed);
  space.sample_uniform(r1, a);
  space.sample_uniform(r2, b);
  CHECK(a == b);
}

}  // namespace

TEST_CASE("every state space model satisfies the metric and interpolation axioms", "[planning][space]") {
  check_space_axioms(SE2Space(0, 10, 0, 8), 1);
  check_space_axioms(SE2Space(-1, 1, -2, 2, 1.7), 2);
  check_space_axioms(RealVectorSpace<>(VectorX::Constant(7, -2.0), VectorX::Constant(7, 3.0)), 3);
  check_space_axioms(RealVectorSpace<3>(Vector3(-1, -2, -3), Vector3(1, 2, 3)), 4);
  check_space_axioms(archetype::CircleSpace{}, 5);
}

TEST_CASE("SE2Space wraps yaw in distance and interpolation", "[planning][space]") {
  const SE2Space s(0, 10, 0, 8, 0.5);
  const Pose2 a{1, 1, pi - 0.1}, b{1, 1, -pi + 0.1};
  CHECK(s.distance(a, b) == Approx(0.5 * 0.2));  // the short way round, not 2 pi - 0.2
  Pose2 m;
  s.interpolate(a, b, 0.5, m);
  CHECK(std::abs(angle_difference(m.yaw, -pi)) < 1e-12);  // crosses the seam
  CHECK(s.satisfies_bounds(m));
  s.interpolate(a, b, 0.25, m);
  CHECK(m.yaw == Approx(pi - 0.05));
  s.interpolate(a, b, 0.75, m);
  CHECK(m.yaw == Approx(-pi + 0.05));
  // pi and -pi are the same heading
  CHECK(s.distance(Pose2{2, 3, pi}, Pose2{2, 3, -pi}) == Approx(0).margin(1e-12));
  // position and yaw add: |(3,4)| + 0.5 * 1
  CHECK(s.distance(Pose2{0, 0, 0}, Pose2{3, 4, 1}) == Approx(5.5));
  // enforce_bounds wraps and clamps
  Pose2 w{11, -1, 3 * pi + 0.25};
  s.enforce_bounds(w);
  CHECK(w.x == 10);
  CHECK(w.y == 0);
  CHECK(w.yaw == Approx(-pi + 0.25));
  CHECK(s.maximum_extent() == Approx(std::hypot(10, 8) + 0.5 * pi));
}

TEMPLATE_TEST_CASE("nearest neighbours are exact", "[planning][nn]", LinearNearest<SE2Space>,
                   KdTreeNearest<SE2Space>) {
  const SE2Space space(0, 10, 0, 8);
  TestType nn(space);
  std::vector<Pose2> pts;
  Rng rng(7);
  for (int round = 0; round < 2; ++round) {  // second round reuses the cleared structure
    nn.clear();
    pts.clear();
    for (int n = 0; n < 1500; ++n) {
      Pose2 p;
      space.sample_uniform(rng, p);
      if (n % 50 == 7) p = Pose2{pts.empty() ? 1.0 : pts[0].x, pts.empty() ? 1.0 : pts[0].y, p.yaw};  // equal x, y
      nn.add(p);
      pts.push_back(p);
      CHECK(nn.size() == pts.size());
      if (n % 37 == 0 || n < 20) {
        Pose2 q;
        space.sample_uniform(rng, q);
        std::size_t best = 0;
        for (std::size_t i = 1; i < pts.size(); ++i)
          if (space.distance(pts[i], q) < space.distance(pts[best], q)) best = i;
        CHECK(nn.nearest(q) == best);
      }
    }
  }
}

TEST_CASE("kd-tree over a joint space agrees with the linear scan", "[planning][nn]") {
  const RealVectorSpace<> space(VectorX::Constant(5, -1.0), VectorX::Constant(5, 1.0));
  LinearNearest<RealVectorSpace<>> lin(space);
  KdTreeNearest<RealVectorSpace<>> kd(space);
  Rng rng(11);
  VectorX s;
  for (int n = 0; n < 2000; ++n) {
    space.sample_uniform(rng, s);
    lin.add(s);
    kd.add(s);
    space.sample_uniform(rng, s);
    if (n % 13 == 0) CHECK(lin.nearest(s) == kd.nearest(s));
  }
}

TEST_CASE("the motion validator checks the end first, then by bisection", "[planning][validator]") {
  using Line = RealVectorSpace<1>;
  const Line space(Line::State(0.0), Line::State(1.0));
  std::vector<double> seen;
  double wall = 2.0;  // states at >= wall are invalid
  auto checker = [&](const Line::State& s) {
    seen.push_back(s[0]);
    return s[0] < wall;
  };
  DiscreteMotionValidator validator(space, checker, 0.125);
  static_assert(motion_validator<decltype(validator), Line>);
  CHECK(validator.check_motion(Line::State(0.0), Line::State(1.0)));
  const std::vector<double> order{1.0, 0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875};
  REQUIRE(seen.size() == order.size());
  for (std::size_t i = 0; i < order.size(); ++i) CHECK(seen[i] == Approx(order[i]));
  CHECK(validator.checks() == 8);

  // An obstacle across the middle is found at the second check.
  seen.clear();
  validator.reset_checks();
  wall = 0.45;
  auto blocked = [&](const Line::State& s) {
    seen.push_back(s[0]);
    return s[0] < 0.45 || s[0] > 0.55;
  };
  DiscreteMotionValidator v2(space, blocked, 0.125);
  CHECK_FALSE(v2.check_motion(Line::State(0.0), Line::State(1.0)));
  CHECK(v2.checks() == 2);

  // n not a power of two: each interior state exactly once
  seen.clear();
  DiscreteMotionValidator v3(space, checker, 1.0 / 7.0 + 1e-12);
  wall = 2.0;
  CHECK(v3.check_motion(Line::State(0.0), Line::State(1.0)));
  std::sort(seen.begin(), seen.end());
  REQUIRE(seen.size() == 7);
  for (std::size_t i = 0; i < 7; ++i) CHECK(seen[i] == Approx(static_cast<double>(i + 1) / 7.0));
}

TEST_CASE("densify keeps waypoints and bounds edge length", "[planning][path]") {
  const SE2Space space(0, 10, 0, 8);
  const std::vector<Pose2> path{{1, 1, 3.0}, {4, 5, -3.0}, {4, 5, -3.0}, {9, 1, 0.5}};
  const auto dense = densify(space, path, 0.1);
  CHECK(dense.front() == path.front());
  CHECK(dense.back() == path.back());
  for (std::size_t i = 1; i < dense.size(); ++i) CHECK(space.distance(dense[i - 1], dense[i]) <= 0.1 + 1e-9);
  CHECK(path_length(space, dense) == Approx(path_length(space, path)));
}

TEST_CASE("SE(2) edges cross the yaw seam the short way", "[planning][validator]") {
  const SE2Space space(0, 10, 0, 8, 0.5);
  std::size_t seen = 0;
  auto checker = [&](const Pose2& p) {
    ++seen;
    return std::abs(p.yaw) > 2.5;  // headings near 0 are blocked
  };
  DiscreteMotionValidator validator(space, checker, 0.01);
  CHECK(validator.check_motion(Pose2{1, 1, 3.0}, Pose2{1, 1, -3.0}));
  CHECK(seen == static_cast<std::size_t>(std::ceil(0.5 * (2 * pi - 6.0) / 0.01)));
  // The long way round (through yaw 0) would be blocked: a state at yaw 0 is invalid.
  CHECK_FALSE(validator.check_motion(Pose2{1, 1, 3.0}, Pose2{1, 1, 0.0}));
}

TEST_CASE("the team motion validator answers as the serial one, for any team size", "[planning][validator][workers]") {
  using Plane = RealVectorSpace<2>;
  const Plane space(Plane::State(0.0, 0.0), Plane::State(1.0, 1.0));
  // Discs of radius 0.05: an edge is blocked where it passes through one.
  std::vector<Plane::State> discs;
  Rng rng(7);
  Plane::State s;
  for (int i = 0; i < 25; ++i) space.sample_uniform(rng, s), discs.push_back(s);
  const auto free_at = [&](const Plane::State& q) {
    for (const Plane::State& c : discs)
      if ((q - c).norm() < 0.05) return false;
    return true;
  };
  auto serial_checker = [&](const Plane::State& q) { return free_at(q); };
  DiscreteMotionValidator serial(space, serial_checker, 0.01);
  auto team_checker = [&](const Plane::State& q, std::size_t) { return free_at(q); };
  static_assert(team_validity_checker<decltype(team_checker), Plane>);
  static_assert(!team_validity_checker<decltype(serial_checker), Plane>);  // no worker argument
  WorkerTeam two(2), three(3);
  TeamMotionValidator alone(space, team_checker, 0.01);
  TeamMotionValidator on_two(space, team_checker, 0.01, &two);
  TeamMotionValidator on_three(space, team_checker, 0.01, &three, 3, 2);
  static_assert(motion_validator<decltype(on_two), Plane>);
  int valid = 0, blocked = 0;
  Plane::State a, b;
  for (int i = 0; i < 400; ++i) {
    space.sample_uniform(rng, a);
    space.sample_uniform(rng, b);
    const bool want = serial.check_motion(a, b);
    (want ? valid : blocked)++;
    REQUIRE(alone.check_motion(a, b) == want);
    REQUIRE(on_two.check_motion(a, b) == want);
    REQUIRE(on_three.check_motion(a, b) == want);
  }
  CHECK(valid > 40);  // both answers well represented
  CHECK(blocked > 40);
  CHECK(alone.checks() == serial.checks());  // alone it is the serial validator, check for check
  CHECK(on_two.checks() >= serial.checks());  // workers may check past the first invalid state
}

TEST_CASE("the team motion validator checks every state of a free edge once, over all workers", "[planning][validator][workers]") {
  using Line = RealVectorSpace<1>;
  const Line space(Line::State(0.0), Line::State(1.0));
  std::mutex m;
  std::vector<double> seen;
  std::vector<std::size_t> by_worker(2, 0);
  auto checker = [&](const Line::State& q, std::size_t w) {
    std::lock_guard<std::mutex> lock(m);
    seen.push_back(q[0]);
    ++by_worker[w];
    return true;
  };
  WorkerTeam team(2);
  TeamMotionValidator v(space, checker, 1.0 / 64);
  REQUIRE(v.check_motion(Line::State(0.0), Line::State(1.0)));
  std::sort(seen.begin(), seen.end());
  REQUIRE(seen.size() == 64);
  for (std::size_t i = 0; i < 64; ++i) CHECK(seen[i] == Approx(static_cast<double>(i + 1) / 64.0));
  seen.clear();
  by_worker.assign(2, 0);
  TeamMotionValidator on_team(space, checker, 1.0 / 64, &team);
  REQUIRE(on_team.check_motion(Line::State(0.0), Line::State(1.0)));
  std::sort(seen.begin(), seen.end());
  REQUIRE(seen.size() == 64);
  for (std::size_t i = 0; i < 64; ++i) CHECK(seen[i] == Approx(static_cast<double>(i + 1) / 64.0));
  CHECK(by_worker[0] == 32 + 1);  // the end b on the caller, then the 63 interior states interleaved
  CHECK(by_worker[1] == 31);
  CHECK(on_team.checks() == 64);
}
