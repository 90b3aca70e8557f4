// Standing trajectories with the feet fixed: soles, balance, limits and collisions at every
// configuration, the stated resolution between consecutive ones; walk_ready_at.
#include <catch2/catch.hpp>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/backends/primitive/backend.hpp"
#include "htamp/collision/concepts.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/walking/standing.hpp"
#include "walking/walking_fixture.hpp"

using namespace htamp;
using namespace htamp::walking;
namespace col = htamp::collision;

namespace {

const walking_test::Robot& robot() {
  static const walking_test::Robot r;
  return r;
}

Isometry3 placed_at(double x, double y, double z) {
  Isometry3 T = Isometry3::Identity();
  T.translation() = Vector3(x, y, z);
  return T;
}

// The walk-ready right palm moved by `d`, as a grasp configuration with the same soles
// (Algorithm 1 with both feet fixed).
std::optional<VectorX> grasp_config(const Vector3& d) {
  const auto& r = robot();
  Isometry3 target = r.frame_at(r.walk_ready, r.r_palm);
  target.translation() += d;
  ik::WholeBodyIkData<kin::Model> wd(r.model);
  return ik::solve_whole_body_ik_for_grasp(r.model, r.limbs, r.fixed_feet_grasp(r.walk_ready, r.r_palm, target),
                                           r.walk_ready, wd);
}

// Every configuration passes the stance check with the start's soles, is collision-free on an
// independent backend, and moves at most the stated resolution from the previous one.
template <class B>
void require_valid_trajectory(const B& checker, const StandingResult& res, const VectorX& from,
                              const VectorX& to, const StandingParams& p = {}) {
  const auto& r = robot();
  INFO(res.failure);
  REQUIRE(res.ok());
  REQUIRE(res.path.size() >= 2);
  CHECK((res.path.front() - from).norm() == 0.0);
  CHECK((res.path.back() - to).norm() == 0.0);
  const ik::StanceConstraints c = r.fixed_feet_grasp(from, r.r_palm, Isometry3::Identity());
  ik::StanceConstraints feet = c;
  feet.hand.reset();
  kin::Data d(r.model);
  const Isometry3 L = r.frame_at(from, r.l_sole), R = r.frame_at(from, r.r_sole);
  for (std::size_t i = 0; i < res.path.size(); ++i) {
    INFO("configuration " << i << " of " << res.path.size());
    const VectorX& q = res.path[i];
    const ik::StanceReport rep = ik::check_stance_constraints(r.model, d, feet, q);
    INFO(rep.describe());
    REQUIRE(rep.ok());
    CHECK(pose_distance(kin::frame_placement(r.model, d, r.l_sole), L).position < 1e-4);
    CHECK(pose_distance(kin::frame_placement(r.model, d, r.r_sole), R).position < 1e-4);
    REQUIRE_FALSE(col::robot_in_collision(checker, std::span<const Isometry3>(d.world_T_frame)));
    if (i > 0) {
      const VectorX& a = res.path[i - 1];
      CHECK((q.tail(q.size() - 7) - a.tail(a.size() - 7)).cwiseAbs().maxCoeff() <= p.max_joint_step + 1e-12);
      CHECK((q.head<3>() - a.head<3>()).norm() <= p.max_pelvis_step + 1e-12);
    }
  }
}

template <class B>
void add_table(B& b) {
  // Near edge 0.45 m ahead of the base, top at 0.72 m (below the walk-ready hands).
  b.add_object("table", col::Box{Vector3(0.8, 1.2, 0.72)}, placed_at(0.85, 0.0, 0.36));
}

// The bench stance standing with its walking base at `base` (the DRC-HUBO's stance width).
std::optional<VectorX> bench_stance_at(const Pose2& base) {
  const auto& r = robot();
  const FootstepParams fp = drchubo::footstep_params();
  return walk_ready_at(r.model, r.legs, r.walk_ready, foot_pose(fp, Foot::left, base).to_isometry(),
                       foot_pose(fp, Foot::right, base).to_isometry());
}

}  // namespace

TEST_CASE("walk_ready_at puts the soles exactly at the given poses, balanced", "[walking][standing]") {
  const auto& r = robot();
  for (const Pose2 base : {Pose2{0, 0, 0}, Pose2{1.2, -0.7, 2.0}, Pose2{-3.0, 4.0, -3.1}}) {
    const auto q = bench_stance_at(base);
    REQUIRE(q);
    const FootstepParams fp = drchubo::footstep_params();
    const Isometry3 L = foot_pose(fp, Foot::left, base).to_isometry();
    const Isometry3 R = foot_pose(fp, Foot::right, base).to_isometry();
    CHECK(pose_distance(r.frame_at(*q, r.l_sole), L).position < 1e-9);
    CHECK(pose_distance(r.frame_at(*q, r.l_sole), L).angle < 1e-9);
    CHECK(pose_distance(r.frame_at(*q, r.r_sole), R).position < 1e-9);
    CHECK(pose_distance(r.frame_at(*q, r.r_sole), R).angle < 1e-9);
    kin::Data d(r.model);
    const auto c = r.fixed_feet_grasp(*q, r.r_palm, Isometry3::Identity());
    ik::StanceConstraints feet = c;
    feet.hand.reset();
    const auto rep = ik::check_stance_constraints(r.model, d, feet, *q);
    INFO(rep.describe());
    CHECK(rep.ok());
    // The upper body is the walk-ready one.
    CHECK((q->tail(r.model.nq() - 7) - r.walk_ready.tail(r.model.nq() - 7)).cwiseAbs().maxCoeff() < 0.05);
  }
  // Soles too far apart for the legs: refused.
  CHECK_FALSE(walk_ready_at(r.model, r.legs, r.walk_ready, placed_at(0, 0.6, 0), placed_at(0, -0.6, 0)));
}

TEMPLATE_TEST_CASE("standing trajectories to a grasp and back keep the feet, balance and limits",
                   "[walking][standing]", backends::PrimitiveBackend, backends::FclBackend) {
  const auto& r = robot();
  TestType b;
  b.set_robot_geometry(r.geometry);
  add_table(b);
  REQUIRE_FALSE(col::robot_in_collision(b, std::span<const Isometry3>([&] {
    kin::Data d(r.model);
    kin::forward_kinematics(r.model, d, r.walk_ready);
    return d.world_T_frame;
  }())));
  backends::FclBackend checker;  // independent re-check
  checker.set_robot_geometry(r.geometry);
  add_table(checker);

  StandingPlanner<drchubo::LegIk, TestType> planner(r.model, r.legs, b);
  Rng rng(1);
  // Palm offsets from walk-ready; Algorithm 1 gives the grasp configuration; those in collision
  // (the coarse hand boxes against the torso) are skipped, and at least three must remain.
  planner.set_soles_from(r.walk_ready);
  int planned = 0;
  for (const Vector3& d : {Vector3(0.12, -0.05, 0.08), Vector3(0.05, 0.05, 0.15), Vector3(0.10, -0.10, 0.02),
                           Vector3(0.15, -0.08, 0.10), Vector3(0.08, -0.15, 0.12), Vector3(0.18, 0.0, 0.05)}) {
    INFO("palm offset " << d.transpose());
    const auto q_grasp = grasp_config(d);
    if (!q_grasp) continue;
    planner.set_soles_from(r.walk_ready);
    if (!planner.valid(*q_grasp)) continue;
    ++planned;
    const StandingResult res = planner.plan(r.walk_ready, *q_grasp, StopCondition::after_seconds(20), rng);
    require_valid_trajectory(checker, res, r.walk_ready, *q_grasp);
    // And back: the reversed list is the way back; planning back gives a valid one too.
    const StandingResult back = planner.plan(*q_grasp, r.walk_ready, StopCondition::after_seconds(20), rng);
    require_valid_trajectory(checker, back, *q_grasp, r.walk_ready);
  }
  CHECK(planned >= 3);
}

TEST_CASE("standing planner refuses bad ends and falls back to the constrained RRT", "[walking][standing]") {
  const auto& r = robot();
  backends::FclBackend b;
  b.set_robot_geometry(r.geometry);
  add_table(b);
  StandingPlanner<drchubo::LegIk, backends::FclBackend> planner(r.model, r.legs, b);
  Rng rng(2);
  const auto q_grasp = grasp_config(Vector3(0.12, -0.05, 0.08));
  REQUIRE(q_grasp);

  SECTION("a goal on other soles") {
    const auto moved = bench_stance_at(Pose2{0.3, 0, 0});
    REQUIRE(moved);
    CHECK(planner.plan(r.walk_ready, *moved, StopCondition::after_seconds(5), rng).status == Status::SolesDiffer);
  }
  SECTION("a start in collision") {
    b.add_object("post", col::Box{Vector3(0.1, 0.1, 2.0)}, placed_at(0.0, 0.0, 1.0));  // through the pelvis
    const auto res = planner.plan(r.walk_ready, *q_grasp, StopCondition::after_seconds(5), rng);
    CHECK(res.status == Status::InvalidStart);
    CHECK(res.path.empty());
  }
  SECTION("a goal out of balance") {
    VectorX q = *q_grasp;
    q.head<2>() += Vector2(0.3, 0.0);  // the pelvis far forward: legs cannot, or CoM out
    CHECK(planner.plan(r.walk_ready, q, StopCondition::after_seconds(5), rng).status != Status::Solved);
  }
  SECTION("the constrained RRT-connect alone gives a valid trajectory") {
    StandingParams rrt_only;
    rrt_only.try_straight = false;
    StandingPlanner<drchubo::LegIk, backends::FclBackend> rrt(r.model, r.legs, b, rrt_only);
    const auto res = rrt.plan(r.walk_ready, *q_grasp, StopCondition::after_seconds(60), rng);
    CHECK(res.used_rrt);
    backends::FclBackend checker;
    checker.set_robot_geometry(r.geometry);
    add_table(checker);
    require_valid_trajectory(checker, res, r.walk_ready, *q_grasp);
  }
}
