#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>
#include <vector>

#include "htamp/core/angles.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/random.hpp"
#include "htamp/core/stop.hpp"
#include "htamp/core/workers.hpp"

using namespace htamp;

TEST_CASE("wrap_angle maps into [-pi, pi)", "[core]") {
  CHECK(wrap_angle(0.0) == 0.0);
  CHECK(wrap_angle(pi) == Approx(-pi));
  CHECK(wrap_angle(3 * pi + 0.1) == Approx(-pi + 0.1));
  CHECK(wrap_angle(-3 * pi - 0.1) == Approx(pi - 0.1));
  CHECK(angle_difference(pi - 0.1, -pi + 0.1) == Approx(0.2));
}

TEST_CASE("sin_cos is within 2.5 ulp of the long-double sine and cosine", "[core]") {
  // The error in units of the last place of the double nearest the exact value.
  const auto ulps = [](double got, long double exact) {
    const double e = static_cast<double>(exact);
    const double ulp = std::nextafter(std::fabs(e), INFINITY) - std::fabs(e);
    return static_cast<double>(std::fabs(static_cast<long double>(got) - exact)) / ulp;
  };
  double worst = 0;
  const auto check = [&](double a) {
    const SinCos r = sin_cos(a);
    worst = std::max({worst, ulps(r.s, std::sin(static_cast<long double>(a))),
                      ulps(r.c, std::cos(static_cast<long double>(a)))});
  };
  Rng rng(7);
  for (int i = 0; i < 200000; ++i) check(uniform(rng, -8.0, 8.0));
  for (int i = 0; i < 20000; ++i) check(uniform(rng, -9.0e4, 9.0e4));
  for (int k = -64; k <= 64; ++k) check(k * pi / 4);  // the quadrant boundaries
  CHECK(worst < 2.5);
  CHECK(sin_cos(0.0).s == 0.0);
  CHECK(sin_cos(0.0).c == 1.0);
  // Outside the reduction's range: std::sin and std::cos.
  CHECK(sin_cos(3.0e7).s == std::sin(3.0e7));
  CHECK(std::isnan(sin_cos(NAN).s));
  CHECK(std::isnan(sin_cos(INFINITY).c));
}

TEST_CASE("Pose2 composes and inverts", "[core]") {
  const Pose2 a{1.0, 2.0, 0.7}, b{-0.3, 0.5, -2.9};
  const Pose2 c = a * b;
  const Isometry3 C = a.to_isometry() * b.to_isometry();
  CHECK(c.x == Approx(C.translation().x()));
  CHECK(c.y == Approx(C.translation().y()));
  CHECK(c.yaw == Approx(yaw_of(C.linear())));
  const Pose2 e = a * a.inverse();
  CHECK(std::abs(e.x) < 1e-12);
  CHECK(std::abs(e.y) < 1e-12);
  CHECK(std::abs(e.yaw) < 1e-12);
}

TEST_CASE("pose_error is zero at the goal and points toward it", "[core]") {
  const Isometry3 g = isometry_from_xyz_wxyz(0.1, 0.2, 0.3, 0.9, 0.1, 0.3, -0.2);
  CHECK(pose_error(g, g).norm() < 1e-12);
  Isometry3 c = g;
  c.translation() += Vector3(0.01, 0, 0);
  CHECK(pose_error(g, c).head<3>().isApprox(Vector3(-0.01, 0, 0)));
}

TEST_CASE("the RNG repeats for a seed and stays in range", "[core]") {
  Rng a(42), b(42);
  for (int i = 0; i < 1000; ++i) {
    const double x = uniform(a, -2.0, 3.0);
    CHECK(x == uniform(b, -2.0, 3.0));
    CHECK(x >= -2.0);
    CHECK(x < 3.0);
    CHECK(uniform_index(a, 7) == uniform_index(b, 7));
  }
}

TEST_CASE("StopCondition honours iterations and cancel", "[core]") {
  auto s = StopCondition::after_iterations(3);
  CHECK_FALSE(s.should_stop(2));
  CHECK(s.should_stop(3));
  std::atomic<bool> cancel{false};
  StopCondition c;
  c.set_cancel_flag(&cancel);
  CHECK_FALSE(c.should_stop());
  cancel = true;
  CHECK(c.should_stop());
  CHECK(StopCondition::after_seconds(-1.0).should_stop());
}

TEST_CASE("WorkerTeam runs the job once on each worker, the caller as worker 0", "[core][workers]") {
  for (std::size_t n : {std::size_t{1}, std::size_t{2}, std::size_t{3}}) {
    WorkerTeam team(n);
    CHECK(team.size() == n);
    const std::thread::id caller = std::this_thread::get_id();
    for (int round = 0; round < 200; ++round) {
      std::vector<std::atomic<int>> calls(n);
      std::atomic<bool> zero_on_caller{false};
      team.run([&](std::size_t w) {
        calls[w].fetch_add(1);
        if (w == 0) zero_on_caller = std::this_thread::get_id() == caller;
      });
      for (std::size_t w = 0; w < n; ++w) REQUIRE(calls[w].load() == 1);
      REQUIRE(zero_on_caller.load());
    }
  }
}

TEST_CASE("WorkerTeam rethrows a worker's exception on the caller and stays usable", "[core][workers]") {
  WorkerTeam team(2);
  CHECK_THROWS_WITH(team.run([](std::size_t w) {
    if (w == 1) throw Error("worker 1 failed");
  }),
                    "worker 1 failed");
  std::atomic<int> sum{0};
  team.run([&](std::size_t w) { sum += static_cast<int>(w) + 1; });
  CHECK(sum.load() == 3);
  CHECK_THROWS_AS(WorkerTeam(0), Error);
}
