// Algorithm 1 on the DRC-HUBO: every returned configuration passes the stance check; unreachable
// targets give nothing.

#include <catch2/catch.hpp>

#include "drchubo_fixture.hpp"
#include "htamp/core/random.hpp"

using namespace htamp;
using htamp::ik_test::DrcHubo;

using htamp::ik_test::robot;

namespace {

/// A right-palm target from FK of a random right-arm configuration at the stance (as the shared
/// benchmark makes them).
Isometry3 random_reachable_target(const DrcHubo& r, Rng& rng) {
  for (;;) {
    VectorX q = r.stance;
    for (Index iq : r.right_arm->q_indices()) {
      const double lo = r.model.lower_limits()[iq], hi = r.model.upper_limits()[iq];
      q[iq] = uniform(rng, std::max(lo, -2.5), std::min(hi, 2.5));
    }
    const Isometry3 T = r.frame_at(q, r.r_palm);
    const Isometry3 P = r.frame_at(q, r.pelvis);
    if ((P.inverse() * T).translation().x() >= 0.2) return T;
  }
}
}  // namespace

TEST_CASE("Alg. 1 with fixed feet: results pass the stance check", "[ik][alg1]") {
  const DrcHubo& r = robot();
  ik::WholeBodyIkData<kin::Model> data(r.model);
  Rng rng(7);
  int solved = 0;
  const int n = 40;
  for (int i = 0; i < n; ++i) {
    ik::StanceConstraints c = r.fixed_feet(r.stance);
    c.hand = ik::HandConstraint{r.r_palm, random_reachable_target(r, rng)};
    const auto q = ik::solve_whole_body_ik_for_grasp(r.model, r.limbs, c, r.stance, data);
    if (!q) {
      WARN("unsolved: " << data.stats.report.describe());
      continue;
    }
    ++solved;
    kin::Data kd(r.model);
    const auto rep = ik::check_stance_constraints(r.model, kd, c, *q);
    INFO(rep.describe());
    CHECK(rep.ok());
    CHECK(rep.foot_position_error <= 1e-4);
    CHECK(rep.hand_angle_error <= 1e-3);
  }
  CHECK(solved >= n * 9 / 10);
}

// A grasp region in the IK: the hand may end anywhere in the TSR. The target pose is 2 m above
// the region (unreachable), so a solver that ignored the region, or a check that measured the
// target, would fail.
TEST_CASE("Alg. 1 with a hand region: the hand ends in the TSR, not at the target", "[ik][alg1][tsr]") {
  const DrcHubo& r = robot();
  ik::WholeBodyIkData<kin::Model> data(r.model);
  kin::Data kd(r.model);
  Rng rng(17);
  int solved = 0;
  const int n = 20;
  for (int i = 0; i < n; ++i) {
    const Isometry3 T = random_reachable_target(r, rng);
    constraints::Bounds b = constraints::symmetric_bounds(0.0, 0.0);
    b.row(constraints::axis::z) << -0.05, 0.05;
    b.row(constraints::axis::yaw) << -0.3, 0.3;
    Isometry3 above = T;
    above.translation().z() += 2.0;
    ik::StanceConstraints c = r.fixed_feet(r.stance);
    c.hand = ik::HandConstraint{r.r_palm, above};
    CHECK_FALSE(ik::solve_whole_body_ik_for_grasp(r.model, r.limbs, c, r.stance, data));
    c.hand->region = constraints::make_tsr(T, Isometry3::Identity(), b);
    const auto q = ik::solve_whole_body_ik_for_grasp(r.model, r.limbs, c, r.stance, data);
    if (!q) continue;
    ++solved;
    const auto rep = ik::check_stance_constraints(r.model, kd, c, *q);
    INFO(rep.describe());
    CHECK(rep.ok());
    const Isometry3 hand = r.frame_at(*q, r.r_palm);
    CHECK(constraints::contains(*c.hand->region, hand, 1e-4));
    CHECK((hand.translation() - above.translation()).norm() > 1.9);
  }
  CHECK(solved >= n * 9 / 10);
}

TEST_CASE("Alg. 1: unreachable targets return nothing", "[ik][alg1]") {
  const DrcHubo& r = robot();
  ik::WholeBodyIkData<kin::Model> data(r.model);
  ik::StanceConstraints c = r.fixed_feet(r.stance);
  Isometry3 far = r.frame_at(r.stance, r.r_palm);
  SECTION("2 m away") { far.translation() += Vector3(2.0, 0, 0); }
  SECTION("under the floor") { far.translation().z() = -0.3; }
  c.hand = ik::HandConstraint{r.r_palm, far};
  const auto q = ik::solve_whole_body_ik_for_grasp(r.model, r.limbs, c, r.stance, data);
  CHECK_FALSE(q.has_value());
  CHECK_FALSE(data.stats.report.ok());
}

TEST_CASE("Alg. 1 without a hand: a balanced stance from a disturbed seed", "[ik][alg1]") {
  const DrcHubo& r = robot();
  ik::WholeBodyIkData<kin::Model> data(r.model);
  const ik::StanceConstraints c = r.fixed_feet(r.stance);
  VectorX seed = r.stance;
  seed[0] += 0.05;  // pelvis shifted: feet off their poses, CoM off centre
  seed[2] -= 0.03;
  const auto q = ik::solve_whole_body_ik_for_grasp(r.model, r.limbs, c, seed, data);
  REQUIRE(q.has_value());
  kin::Data kd(r.model);
  CHECK(ik::check_stance_constraints(r.model, kd, c, *q).ok());
}

TEST_CASE("Stance check names the failed constraint", "[ik][check]") {
  const DrcHubo& r = robot();
  kin::Data kd(r.model);
  ik::StanceConstraints c = r.fixed_feet(r.stance);
  CHECK(ik::check_stance_constraints(r.model, kd, c, r.stance).ok());
  VectorX q = r.stance;
  q[2] += 0.01;  // lifts both feet 1 cm
  auto rep = ik::check_stance_constraints(r.model, kd, c, q);
  CHECK(rep.failure == ik::StanceFailure::foot_pose);
  CHECK(rep.foot_position_error == Approx(0.01).margin(1e-9));
  q = r.stance;
  q[r.model.idx_q("RKP")] = 100.0;
  rep = ik::check_stance_constraints(r.model, kd, c, q);
  CHECK(rep.joint_violation > 1.0);
  CHECK(rep.worst_joint == r.model.idx_q("RKP"));
  // A self-collision callable that always reports a collision is heard.
  rep = ik::check_stance_constraints(r.model, kd, c, r.stance,
                                     [](const Eigen::Ref<const VectorX>&) { return true; });
  CHECK(rep.failure == ik::StanceFailure::self_collision);
  // Hand off target.
  c.hand = ik::HandConstraint{r.r_palm, r.frame_at(r.stance, r.r_palm)};
  CHECK(ik::check_stance_constraints(r.model, kd, c, r.stance).ok());
  c.hand->world_T_target.translation().x() += 2e-4;
  rep = ik::check_stance_constraints(r.model, kd, c, r.stance);
  CHECK(rep.failure == ik::StanceFailure::hand_pose);
  CHECK(rep.hand_position_error == Approx(2e-4).margin(1e-9));
}
