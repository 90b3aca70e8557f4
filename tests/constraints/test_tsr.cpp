#include <catch2/catch.hpp>

#include "htamp/constraints/tsr.hpp"
#include "htamp/constraints/tsr_chain.hpp"
#include "htamp/constraints/tsr_factories.hpp"

using namespace htamp;
using namespace htamp::constraints;

namespace {

Isometry3 xyzrpy(double x, double y, double z, double r, double p, double yw) {
  Vector6 c;
  c << x, y, z, r, p, yw;
  return isometry_from_xyzrpy(c);
}

Vector6 v6(double a, double b, double c, double d, double e, double f) {
  Vector6 v;
  v << a, b, c, d, e, f;
  return v;
}

// A generic TSR: w rotated and offset in the world, e offset from w.
TaskSpaceRegion example_tsr() {
  Bounds b;
  b << -0.1, 0.1,  // x
      0.0, 0.0,    // y
      0.0, 0.2,    // z
      -0.05, 0.05, // roll
      0.0, 0.0,    // pitch
      -0.5, 0.5;   // yaw
  return make_tsr(xyzrpy(1.0, 2.0, 0.5, 0.0, 0.0, pi / 2), xyzrpy(0.0, 0.0, 0.1, 0.0, 0.0, 0.0), b);
}

Bounds big_range() {
  Bounds r;
  r.col(0).setConstant(-10.0);
  r.col(1).setConstant(10.0);
  return r;
}

const HandAxes palm_minus_z{-Vector3::UnitZ(), Vector3::UnitX()};

}  // namespace

TEST_CASE("rpy round-trips, also at the gimbal lock, and the alternate triple is the same rotation",
          "[constraints][tsr]") {
  Rng rng(7);
  for (int k = 0; k < 1000; ++k) {
    const Matrix3 R = Quaternion(normal(rng), normal(rng), normal(rng), normal(rng))
                          .normalized()
                          .toRotationMatrix();
    const Vector3 rpy = rpy_from_rotation(R);
    CHECK(std::abs(rpy[1]) <= pi / 2 + 1e-12);
    CHECK((rotation_from_rpy(rpy[0], rpy[1], rpy[2]) - R).norm() < 1e-9);
    const Vector3 alt = alternate_rpy(rpy);
    CHECK((rotation_from_rpy(alt[0], alt[1], alt[2]) - R).norm() < 1e-9);
  }
  for (const double p : {pi / 2, -pi / 2}) {
    const Matrix3 R = rotation_from_rpy(0.3, p, -0.4);
    const Vector3 rpy = rpy_from_rotation(R);
    CHECK(rpy[1] == Approx(p));
    CHECK((rotation_from_rpy(rpy[0], rpy[1], rpy[2]) - R).norm() < 1e-9);
  }
}

TEST_CASE("interval and arc displacements, hand-computed", "[constraints][tsr]") {
  CHECK(interval_displacement(0.5, 0.0, 1.0) == 0.0);
  CHECK(interval_displacement(1.5, 0.0, 1.0) == Approx(0.5));
  CHECK(interval_displacement(-0.25, 0.0, 1.0) == Approx(-0.25));
  CHECK(interval_displacement(1e9, -infinity, infinity) == 0.0);
  CHECK(interval_displacement(-3.0, -1.0, infinity) == Approx(-2.0));
  // Ordinary arc.
  CHECK(angle_interval_displacement(0.3, -0.5, 0.5) == 0.0);
  CHECK(angle_interval_displacement(0.7, -0.5, 0.5) == Approx(0.2));
  CHECK(angle_interval_displacement(-0.6, -0.5, 0.5) == Approx(-0.1));
  CHECK(angle_interval_displacement(0.7 + 4 * pi, -0.5, 0.5) == Approx(0.2));
  // The arc [3.0, 3.3] crosses pi.
  CHECK(angle_interval_displacement(3.1, 3.0, 3.3) == 0.0);
  CHECK(angle_interval_displacement(-3.0, 3.0, 3.3) == 0.0);  // -3.0 + 2 pi = 3.283
  CHECK(angle_interval_displacement(2.9, 3.0, 3.3) == Approx(-0.1));
  CHECK(angle_interval_displacement(-2.9, 3.0, 3.3) == Approx(-2.9 + 2 * pi - 3.3));
  CHECK(angle_interval_displacement(0.0, 3.0, 3.3) == Approx(2 * pi - 3.3));  // nearer hi going round
  CHECK(angle_interval_clamp(-2.9, 3.0, 3.3) == Approx(3.3));
  CHECK(angle_interval_clamp(-3.0, 3.0, 3.3) == Approx(-3.0 + 2 * pi));
  // Full circles and infinite arcs hold every angle.
  CHECK(angle_interval_displacement(2.0, -pi, pi) == 0.0);
  CHECK(angle_interval_displacement(2.0, -infinity, infinity) == 0.0);
  CHECK(angle_interval_displacement(2.0, 0.0, infinity) == 0.0);
}

TEST_CASE("TSR displacement and distance: inside, and outside each bound in turn",
          "[constraints][tsr]") {
  const TaskSpaceRegion tsr = example_tsr();
  const Vector6 inside = v6(0.05, 0.0, 0.1, 0.02, 0.0, 0.3);
  CHECK(displacement(tsr, pose_at(tsr, inside)).norm() < 1e-12);
  CHECK(contains(tsr, pose_at(tsr, inside)));

  // Beyond the max (or under the min) of one coordinate at a time.
  const Vector6 beyond_hi = v6(0.13, 0.03, 0.27, 0.09, 0.04, 0.9);
  const Vector6 beyond_lo = v6(-0.13, -0.03, -0.07, -0.09, -0.04, -0.9);
  for (int i = 0; i < 6; ++i) {
    Vector6 d = inside;
    d[i] = beyond_hi[i];
    Vector6 expected = Vector6::Zero();
    expected[i] = beyond_hi[i] - tsr.Bw(i, 1);
    INFO("coordinate " << i << " above");
    CHECK((displacement(tsr, pose_at(tsr, d)) - expected).norm() < 1e-9);
    CHECK(distance(tsr, pose_at(tsr, d)) == Approx(std::abs(expected[i])));
    CHECK_FALSE(contains(tsr, pose_at(tsr, d)));

    d[i] = beyond_lo[i];
    expected[i] = beyond_lo[i] - tsr.Bw(i, 0);
    INFO("coordinate " << i << " below");
    CHECK((displacement(tsr, pose_at(tsr, d)) - expected).norm() < 1e-9);
  }
  // Several at once: the norm of the per-coordinate displacements.
  const Vector6 d = v6(0.3, -0.05, 0.1, 0.0, 0.0, 0.7);
  CHECK((displacement(tsr, pose_at(tsr, d)) - v6(0.2, -0.05, 0, 0, 0, 0.2)).norm() < 1e-9);
  CHECK(distance(tsr, pose_at(tsr, d)) == Approx(std::sqrt(0.04 + 0.0025 + 0.04)));
}

TEST_CASE("the displacement is measured in the w frame, not the world frame", "[constraints][tsr]") {
  const TaskSpaceRegion tsr = example_tsr();  // w is yawed by +90 degrees
  // A world +x step is a w -y step; y is fixed at 0, so it shows as y displacement -0.02.
  Isometry3 T = pose_at(tsr, v6(0, 0, 0.1, 0, 0, 0));
  T.translation() += Vector3(0.02, 0, 0);
  CHECK((displacement(tsr, T) - v6(0, -0.02, 0, 0, 0, 0)).norm() < 1e-12);
}

TEST_CASE("infinite bounds: a free foot anywhere flat on the ground is inside", "[constraints][tsr]") {
  const TaskSpaceRegion foot = free_foot_tsr(0.0);
  CHECK(contains(foot, xyzrpy(100.0, -50.0, 0.0, 0.0, 0.0, 2.5)));
  CHECK(contains(foot, xyzrpy(-3.0, 7.0, 0.0, 0.0, 0.0, -3.1)));
  CHECK((displacement(foot, xyzrpy(100.0, -50.0, 0.01, 0.0, 0.0, 2.5)) - v6(0, 0, 0.01, 0, 0, 0))
            .norm() < 1e-12);
  CHECK((displacement(foot, xyzrpy(1.0, 2.0, 0.0, 0.05, -0.02, 1.0)) - v6(0, 0, 0, 0.05, -0.02, 0))
            .norm() < 1e-9);
  const TaskSpaceRegion raised = free_foot_tsr(0.3, 1e-4, 1e-3);
  CHECK(contains(raised, xyzrpy(1.0, 2.0, 0.3 + 0.9e-4, 0.0009, 0.0, 1.0)));
  CHECK_FALSE(contains(raised, xyzrpy(1.0, 2.0, 0.3 + 1.1e-4, 0.0, 0.0, 1.0)));
  CHECK(constrained_axes(foot) == std::array<bool, 6>{false, false, true, true, true, false});
  CHECK(constrained_mask(foot) == v6(0, 0, 1, 1, 1, 0));
}

TEST_CASE("a TSR whose yaw bounds cross +-pi", "[constraints][tsr]") {
  Bounds b = Bounds::Zero();
  b.row(axis::yaw) << 3.0, 3.3;
  const TaskSpaceRegion tsr = make_tsr(xyzrpy(0.5, 0.0, 1.0, 0, 0, 0), Isometry3::Identity(), b);
  const Isometry3 w = tsr.world_T_w;
  CHECK(contains(tsr, w * xyzrpy(0, 0, 0, 0, 0, 3.1)));
  CHECK(contains(tsr, w * xyzrpy(0, 0, 0, 0, 0, -3.0)));
  CHECK(contains(tsr, w * xyzrpy(0, 0, 0, 0, 0, pi)));
  CHECK(displacement(tsr, w * xyzrpy(0, 0, 0, 0, 0, 2.9))[axis::yaw] == Approx(-0.1));
  CHECK(displacement(tsr, w * xyzrpy(0, 0, 0, 0, 0, -2.9))[axis::yaw] ==
        Approx(-2.9 + 2 * pi - 3.3));
  CHECK_FALSE(contains(tsr, w * xyzrpy(0, 0, 0, 0, 0, 0.0)));
  // Closest pose: the near end of the arc.
  const Isometry3 c = closest_pose(tsr, w * xyzrpy(0, 0, 0, 0, 0, 2.9));
  CHECK(std::abs(angle_difference(yaw_of(c.linear()), 3.0)) < 1e-12);
  const Isometry3 c2 = closest_pose(tsr, w * xyzrpy(0, 0, 0, 0, 0, -2.8));
  CHECK(std::abs(angle_difference(yaw_of(c2.linear()), 3.3)) < 1e-12);
  // Samples stay in the arc and fall on both sides of pi.
  Rng rng(11);
  int positive = 0, negative = 0;
  for (int k = 0; k < 10000; ++k) {
    const Isometry3 s = sample(tsr, rng, big_range());
    REQUIRE(contains(tsr, s, 1e-9));
    (yaw_of(s.linear()) > 0 ? positive : negative)++;
  }
  CHECK(positive > 3000);  // [3.0, pi] is 0.142 of the 0.3 arc
  CHECK(negative > 3000);
}

TEST_CASE("bounds beyond pi/2 in pitch are met through the alternate rpy triple",
          "[constraints][tsr]") {
  Bounds b = Bounds::Zero();
  b.row(axis::pitch) << 2.0, 2.2;
  const TaskSpaceRegion tsr = make_tsr(Isometry3::Identity(), Isometry3::Identity(), b);
  CHECK(contains(tsr, xyzrpy(0, 0, 0, 0, 2.1, 0), 1e-9));
  CHECK(distance(tsr, xyzrpy(0, 0, 0, 0, 2.3, 0)) == Approx(0.1));
  // And a palm-down roll bound around pi.
  Bounds r = Bounds::Zero();
  r.row(axis::roll) << pi - 0.1, pi + 0.1;
  r.row(axis::yaw) << -pi, pi;
  const TaskSpaceRegion down = make_tsr(Isometry3::Identity(), Isometry3::Identity(), r);
  CHECK(contains(down, xyzrpy(0, 0, 0, -pi + 0.05, 0, 1.0), 1e-9));
  CHECK(contains(down, xyzrpy(0, 0, 0, pi - 0.05, 0, -2.0), 1e-9));
  CHECK(distance(down, xyzrpy(0, 0, 0, pi - 0.15, 0, 0.3)) == Approx(0.05));
}

TEST_CASE("closest pose: inside the TSR, the pose itself when inside, idempotent",
          "[constraints][tsr]") {
  const TaskSpaceRegion tsr = example_tsr();
  Rng rng(3);
  for (int k = 0; k < 500; ++k) {
    const Vector6 d = v6(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
                         uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5), uniform(rng, -pi, pi));
    const Isometry3 T = pose_at(tsr, d);
    const Isometry3 C = closest_pose(tsr, T);
    REQUIRE(contains(tsr, C, 1e-9));
    CHECK(pose_distance(closest_pose(tsr, C), C).position < 1e-12);
    // The coordinates of the closest pose differ from the pose's by the displacement.
    const TsrProjection p = project(tsr, T);
    CHECK((p.coordinates - p.clamped - p.displacement).cwiseAbs().maxCoeff() < 1e-12);
  }
  const Isometry3 in = pose_at(tsr, v6(0.05, 0, 0.1, 0.01, 0, -0.2));
  const PoseDistance same = pose_distance(closest_pose(tsr, in), in);
  CHECK(same.position < 1e-12);
  CHECK(same.angle < 1e-9);
  // Hand-computed: x past its max by 0.2 moves back to x = 0.1 in w, i.e. world -y (w yawed 90 deg).
  const Isometry3 out = pose_at(tsr, v6(0.3, 0, 0.1, 0, 0, 0));
  const Isometry3 c = closest_pose(tsr, out);
  CHECK((c.translation() - (out.translation() + Vector3(0, -0.2, 0))).norm() < 1e-12);
}

TEST_CASE("uniform sampling stays inside and covers the bounds", "[constraints][tsr]") {
  const TaskSpaceRegion tsr = example_tsr();
  Rng rng(2024);
  Vector6 lo = Vector6::Constant(1e9), hi = Vector6::Constant(-1e9);
  for (int k = 0; k < 10000; ++k) {
    const Vector6 d = sample_coordinates(tsr, rng, big_range());
    lo = lo.cwiseMin(d);
    hi = hi.cwiseMax(d);
    REQUIRE(contains(tsr, pose_at(tsr, d), 1e-9));
  }
  for (int i = 0; i < 6; ++i) {
    CHECK(lo[i] >= tsr.Bw(i, 0));
    CHECK(hi[i] <= tsr.Bw(i, 1));
    CHECK(lo[i] < tsr.Bw(i, 0) + 0.01 * (tsr.Bw(i, 1) - tsr.Bw(i, 0)) + 1e-15);
    CHECK(hi[i] > tsr.Bw(i, 1) - 0.01 * (tsr.Bw(i, 1) - tsr.Bw(i, 0)) - 1e-15);
  }
  // The same seed gives the same samples.
  Rng a(5), b(5);
  CHECK(pose_distance(sample(tsr, a, big_range()), sample(tsr, b, big_range())).position == 0.0);
}

TEST_CASE("sampling with infinite bounds: a finite range, or the reference pose's value",
          "[constraints][tsr]") {
  const TaskSpaceRegion foot = free_foot_tsr(0.0);
  Rng rng(9);
  CHECK_THROWS_AS(sample(foot, rng, foot.Bw), Error);
  Bounds range = big_range();
  range.row(axis::x) << 2.0, 3.0;
  range.row(axis::y) << -1.0, -0.5;
  for (int k = 0; k < 10000; ++k) {
    const Isometry3 s = sample(foot, rng, range);
    REQUIRE(contains(foot, s, 1e-9));
    REQUIRE(s.translation().x() >= 2.0);
    REQUIRE(s.translation().x() < 3.0);
    REQUIRE(s.translation().y() >= -1.0);
    REQUIRE(s.translation().y() < -0.5);
  }
  // The reference overload keeps x, y and (infinite) yaw, and puts the foot flat on the ground.
  const Isometry3 ref = xyzrpy(4.0, -2.0, 0.2, 0.1, 0.0, 1.2);
  const Isometry3 s = sample(foot, rng, ref);
  CHECK(s.translation().isApprox(Vector3(4.0, -2.0, 0.0)));
  CHECK(yaw_of(s.linear()) == Approx(1.2));
  CHECK(contains(foot, s, 1e-9));
}

TEST_CASE("twist_error toward the TSR vanishes inside and reaches the closest pose",
          "[constraints][tsr]") {
  const TaskSpaceRegion tsr = example_tsr();
  CHECK(twist_error(tsr, pose_at(tsr, v6(0.05, 0, 0.1, 0.02, 0, 0.3))).norm() < 1e-12);
  CHECK(twist_error_in_w(tsr, pose_at(tsr, v6(-0.1, 0, 0.2, 0.05, 0, -0.5))).norm() < 1e-9);
  Rng rng(17);
  for (int k = 0; k < 200; ++k) {
    const Isometry3 T = pose_at(tsr, v6(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1),
                                        uniform(rng, -0.4, 0.4), uniform(rng, -0.4, 0.4),
                                        uniform(rng, -pi, pi)));
    const Vector6 e = twist_error(tsr, T);
    // Applying the world-frame twist once lands on the closest pose (pose_error's convention).
    Isometry3 moved = T;
    moved.translation() += e.head<3>();
    moved.linear() = Eigen::AngleAxisd(e.tail<3>().norm(), e.tail<3>().normalized()) * T.linear();
    const PoseDistance pd = pose_distance(moved, closest_pose(tsr, T));
    CHECK(pd.position < 1e-12);
    CHECK(pd.angle < 1e-9);
    CHECK(contains(tsr, moved, 1e-9));
  }
  // For a free foot the w-frame error is zero on the unconstrained rows.
  const TaskSpaceRegion foot = free_foot_tsr(0.0);
  const Vector6 ef = twist_error_in_w(foot, xyzrpy(3.0, 1.0, 0.05, 0.1, -0.05, 2.0));
  CHECK(ef[axis::x] == Approx(0.0).margin(1e-12));
  CHECK(ef[axis::y] == Approx(0.0).margin(1e-12));
  CHECK(ef[axis::z] == Approx(-0.05));
  // Undoing roll and pitch together turns about z too, at second order (~ roll * pitch / 2).
  CHECK(std::abs(ef[axis::yaw]) <= 0.1 * 0.05);
  CHECK(std::abs(ef[axis::yaw]) > 0.0);
  // With roll alone there is no such term.
  CHECK(twist_error_in_w(foot, xyzrpy(3.0, 1.0, 0.0, 0.1, 0.0, 2.0))[axis::yaw] ==
        Approx(0.0).margin(1e-12));
}

TEST_CASE("a TSR chain composes its links and finds its distance", "[constraints][tsr]") {
  // Link 0: a door turning on its hinge at (1, 0, 0), 0..90 degrees; its e frame is the handle.
  Bounds hinge = Bounds::Zero();
  hinge.row(axis::yaw) << 0.0, pi / 2;
  const TaskSpaceRegion door = make_tsr(xyzrpy(1.0, 0.0, 0.0, 0, 0, 0), xyzrpy(0.8, 0.0, 1.0, 0, 0, 0),
                                        hinge);
  // Link 1: the hand anywhere 5 cm along the handle, 10 cm in front of it, facing it.
  Bounds along = Bounds::Zero();
  along.row(axis::x) << -0.05, 0.05;
  const TaskSpaceRegion grasp = make_tsr(Isometry3::Identity(), xyzrpy(0.0, -0.1, 0.0, 0, 0, pi / 2),
                                         along);
  TsrChain chain(door);
  chain.push_back(grasp);

  ChainCoordinates d = ChainCoordinates::Zero();
  d.col(0) = v6(0, 0, 0, 0, 0, 0.4);
  d.col(1) = v6(0.03, 0, 0, 0, 0, 0);
  const Isometry3 expected = door.world_T_w * isometry_from_xyzrpy(d.col(0)) * door.w_T_e *
                             grasp.world_T_w * isometry_from_xyzrpy(d.col(1)) * grasp.w_T_e;
  CHECK(pose_distance(chain_pose(chain, d), expected).position < 1e-12);
  // Hand-computed position: hinge (1,0,0) + R(0.4) * (0.8 + 0.03, -0.1, 1.0).
  const Vector3 p = Vector3(1, 0, 0) + Eigen::AngleAxisd(0.4, Vector3::UnitZ()) * Vector3(0.83, -0.1, 1);
  CHECK((chain_pose(chain, d).translation() - p).norm() < 1e-12);

  Rng rng(23);
  for (int k = 0; k < 200; ++k) {
    const Isometry3 s = sample(chain, rng, big_range());
    INFO("sample " << k);
    REQUIRE(distance(chain, s) < 1e-6);
    // Raised 0.3 m: no link changes z, so the distance is exactly 0.3.
    Isometry3 up = s;
    up.translation().z() += 0.3;
    CHECK(distance(chain, up) == Approx(0.3).epsilon(1e-6));
    CHECK_FALSE(contains(chain, up));
    CHECK(std::abs(closest_pose(chain, up).translation().z() - s.translation().z()) < 1e-6);
  }
  // Past the hinge's 90 degrees by 0.3 rad: no coordinate makes up the yaw.
  ChainCoordinates beyond = ChainCoordinates::Zero();
  beyond.col(0) = v6(0, 0, 0, 0, 0, pi / 2 + 0.3);
  CHECK(distance(chain, chain_pose(chain, beyond)) >= 0.3 - 1e-9);  // the yaw alone is 0.3 off
  // A one-link chain is its TSR.
  const TsrChain single(example_tsr());
  const Isometry3 T = pose_at(example_tsr(), v6(0.3, -0.05, 0.1, 0, 0, 0.7));
  CHECK(distance(single, T) == Approx(distance(example_tsr(), T)));
  TsrChain full;
  for (int k = 0; k < max_chain_length; ++k) full.push_back(door);
  CHECK_THROWS_AS(full.push_back(door), Error);
}

TEST_CASE("the paper's TSRs: fixed foot, block grasps, button press", "[constraints][tsr]") {
  const Isometry3 sole = xyzrpy(0.1, 0.09, 0.0, 0, 0, 0.2);
  const TaskSpaceRegion fixed = fixed_foot_tsr(sole);
  CHECK(contains(fixed, sole));
  CHECK(constrained_axes(fixed) == std::array<bool, 6>{true, true, true, true, true, true});
  Isometry3 moved = sole;
  moved.translation().x() += 1e-3;
  CHECK(distance(fixed, moved) == Approx(1e-3));
  const TaskSpaceRegion tolerant = fixed_foot_tsr(sole, 1e-4, 1e-3);
  moved = sole;
  moved.translation().y() += 0.9e-4;
  CHECK(contains(tolerant, moved));
  moved.translation().y() += 0.2e-4;
  CHECK_FALSE(contains(tolerant, moved));

  const Isometry3 block = xyzrpy(0.6, -0.2, 0.8, 0, 0, 0.5);
  const TaskSpaceRegion top = block_grasp_tsr(block, top_grasp_approach(0.05, palm_minus_z));
  const TaskSpaceRegion side = block_grasp_tsr(block, side_grasp_approach(0.04, 0.01, palm_minus_z));
  CHECK(constrained_axes(top) == std::array<bool, 6>{true, true, true, true, true, false});
  Rng rng(31);
  for (int k = 0; k < 1000; ++k) {
    const Isometry3 t = sample(top, rng, big_range());
    CHECK((t.translation() - Vector3(0.6, -0.2, 0.85)).norm() < 1e-12);
    CHECK((t.linear() * palm_minus_z.palm_normal - Vector3(0, 0, -1)).norm() < 1e-12);
    const Isometry3 s = sample(side, rng, big_range());
    const Vector3 to_axis = Vector3(0.6, -0.2, s.translation().z()) - s.translation();
    CHECK(to_axis.norm() == Approx(0.04));
    CHECK(s.translation().z() == Approx(0.81));
    CHECK((s.linear() * palm_minus_z.palm_normal - to_axis.normalized()).norm() < 1e-9);
    CHECK(contains(top, t, 1e-9));
    CHECK(contains(side, s, 1e-9));
  }
  // The palm 5 cm above the block at any yaw is a top grasp; tilted by 0.1 rad it is not.
  const Isometry3 yawed = block * xyzrpy(0, 0, 0, 0, 0, 2.5) * top_grasp_approach(0.05, palm_minus_z);
  CHECK(contains(top, yawed, 1e-9));
  CHECK_FALSE(contains(top, block * xyzrpy(0, 0, 0, 0.1, 0, 2.5) *
                                top_grasp_approach(0.05, palm_minus_z)));

  const TaskSpaceRegion press = press_tsr(Vector3(1.0, 0.5, 0.9), 0.02, palm_minus_z);
  for (int k = 0; k < 100; ++k) {
    const Isometry3 p = sample(press, rng, big_range());
    CHECK((p.translation() - Vector3(1.0, 0.5, 0.92)).norm() < 1e-12);
    CHECK((p.linear() * palm_minus_z.palm_normal - Vector3(0, 0, -1)).norm() < 1e-12);
  }
  CHECK_THROWS_AS(hand_pose(Vector3::Zero(), Vector3::UnitZ(), Vector3::UnitZ(), palm_minus_z), Error);

  // A box's side grasps: any yaw about its axis, within the height band; placed at the box's pose.
  const TaskSpaceRegion band = placed_at(block, box_side_grasp_tsr(side_grasp_approach(0.04, 0.0, palm_minus_z), -0.02, 0.02));
  CHECK(constrained_axes(band) == std::array<bool, 6>{true, true, true, true, true, false});  // a finite band restricts z
  for (int k = 0; k < 1000; ++k) {
    const Isometry3 s = sample(band, rng, big_range());
    const Vector3 to_axis = Vector3(0.6, -0.2, s.translation().z()) - s.translation();
    CHECK(to_axis.norm() == Approx(0.04));
    CHECK(std::abs(s.translation().z() - 0.8) <= 0.02 + 1e-12);
    CHECK((s.linear() * palm_minus_z.palm_normal - to_axis.normalized()).norm() < 1e-9);
  }
  CHECK(contains(band, block * xyzrpy(0, 0, 0.019, 0, 0, -2.0) * side_grasp_approach(0.04, 0.0, palm_minus_z), 1e-9));
  CHECK_FALSE(contains(band, block * xyzrpy(0, 0, 0.021, 0, 0, -2.0) * side_grasp_approach(0.04, 0.0, palm_minus_z), 1e-4));
  CHECK_FALSE(contains(band, block * xyzrpy(0.01, 0, 0, 0, 0, -2.0) * side_grasp_approach(0.04, 0.0, palm_minus_z), 1e-4));
  CHECK_THROWS_AS(box_side_grasp_tsr(Isometry3::Identity(), 0.01, -0.01), Error);
}

TEST_CASE("invalid bounds are refused", "[constraints][tsr]") {
  Bounds b = Bounds::Zero();
  b(axis::z, 0) = 0.1;  // min > max
  CHECK_THROWS_AS(make_tsr(Isometry3::Identity(), Isometry3::Identity(), b), Error);
  b = Bounds::Zero();
  b(axis::x, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(make_tsr(Isometry3::Identity(), Isometry3::Identity(), b), Error);
  CHECK_THROWS_AS(fixed_foot_tsr(Isometry3::Identity(), -1.0), Error);
}
