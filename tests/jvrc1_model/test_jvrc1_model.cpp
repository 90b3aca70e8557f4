// The bundled JVRC-1: its model (sizes, mass, frames), the closed-form limb IK on its offset legs
// and arms, the convex hulls as its collision geometry, the walk-ready stance (flat soles,
// balanced, free of self-collision) and its grasp seeds.
#include <catch2/catch.hpp>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/backends/primitive/backend.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/random.hpp"
#include "htamp/ik/hierarchy_fallback.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/robots/jvrc1/robot.hpp"
#include "programs.hpp"

using namespace htamp;

namespace {

const jvrc1::Robot& robot() { return instances::bundled_jvrc1(); }

template <class Solver>
void check_limb(const Solver& ik, Rng& rng, const char* what) {
  using Q = typename Solver::Configuration;
  int solved = 0;
  for (int k = 0; k < 300; ++k) {
    Q q;
    for (int i = 0; i < Solver::num_joints; ++i) q[i] = uniform(rng, ik.lower(i), ik.upper(i));
    const Isometry3 target = ik.forward(q);
    typename Solver::Solutions sols;
    const int n = ik.solve(target, ik.parameter_of(q), sols);
    INFO(what << " sample " << k);
    REQUIRE(n >= 1);  // q itself is a solution with its own parameter
    bool found_q = false;
    for (int s = 0; s < n; ++s) {
      const PoseDistance d = pose_distance(ik.forward(sols[s]), target);
      REQUIRE(d.position < 1e-9);
      REQUIRE(d.angle < 1e-9);
      for (int i = 0; i < Solver::num_joints; ++i) REQUIRE((sols[s][i] >= ik.lower(i) && sols[s][i] <= ik.upper(i)));
      found_q = found_q || (sols[s] - q).cwiseAbs().maxCoeff() < 1e-6;
    }
    CHECK(found_q);
    ++solved;
  }
  CHECK(solved == 300);
}

}  // namespace

TEST_CASE("the bundled JVRC-1 loads with its sizes, mass and frames", "[jvrc1]") {
  const kin::Model& m = robot().model;
  CHECK(m.has_floating_base());
  CHECK(m.nq() == 7 + 32);  // 44 reference joints minus the 12 finger joints (fixed open here)
  CHECK(m.total_mass() == Approx(62.4).margin(0.01));
  for (const std::string_view f : {jvrc1::left_sole_frame, jvrc1::right_sole_frame, jvrc1::left_hand_frame,
                                   jvrc1::right_hand_frame, jvrc1::pelvis_frame, jvrc1::torso_frame})
    CHECK(m.has_frame(f));
  // A JVRC-1 URDF without a leg joint is refused, naming the file and the joint.
  CHECK_THROWS_WITH(jvrc1::load_model_from(std::string(HTAMP_DATA_DIR) + "/robots/drchubo/drchubo.urdf"),
                    Catch::Contains("drchubo.urdf") && Catch::Contains("L_HIP_P") && Catch::Contains("JVRC-1"));
}

TEST_CASE("the JVRC-1's legs and arms have exact closed-form IK despite their offsets", "[jvrc1][ik]") {
  Rng rng(5);
  check_limb(*robot().left_leg, rng, "left leg");
  check_limb(*robot().right_leg, rng, "right leg");
  check_limb(*robot().left_arm, rng, "left arm");
  check_limb(*robot().right_arm, rng, "right arm");
  // The model's own forward kinematics agrees with the solver's at a random configuration.
  kin::Data d(robot().model);
  VectorX q = robot().walk_ready_q;
  const auto idx = robot().right_leg->q_indices();
  jvrc1::Robot::LegIk::Configuration ql;
  for (int i = 0; i < 6; ++i) ql[i] = q[idx[static_cast<std::size_t>(i)]] = uniform(rng, robot().right_leg->lower(i), robot().right_leg->upper(i));
  kin::forward_kinematics(robot().model, d, q);
  const Isometry3 pelvis = kin::frame_placement(robot().model, d, robot().pelvis);
  const Isometry3 sole = kin::frame_placement(robot().model, d, robot().r_sole);
  const PoseDistance e = pose_distance(pelvis.inverse() * sole, robot().right_leg->forward(ql));
  CHECK(e.position < 1e-12);
  CHECK(e.angle < 1e-12);
}

TEST_CASE("the JVRC-1's collision geometry is the links' convex hulls", "[jvrc1][geometry]") {
  const collision::RobotGeometry& g = robot().geometry;
  CHECK(g.links.size() == 35);
  for (const auto& l : g.links) {
    INFO(l.name);
    REQUIRE(std::holds_alternative<collision::Convex>(l.shape));
    CHECK(std::get<collision::Convex>(l.shape).hull->vertices.size() >= 20);
  }
}

TEMPLATE_TEST_CASE("the JVRC-1 stands walk-ready: soles flat, balanced, clear of itself", "[jvrc1][stance]",
                   backends::FclBackend, backends::PrimitiveBackend) {
  const jvrc1::Robot& r = robot();
  const Pose2 base{0.4, -0.2, 0.7};
  const VectorX q = r.walk_ready_at(base);
  kin::Data d(r.model);
  const ik::StanceReport rep = ik::check_stance_constraints(r.model, d, r.fixed_feet(base), q);
  INFO(rep.describe());
  CHECK(rep.failure == ik::StanceFailure::none);
  CHECK(rep.com_distance < -0.02);  // the CoM 2 cm or more inside the support polygon
  const Pose2 s = r.stance_of(d, q);
  CHECK(s.x == Approx(base.x).margin(1e-9));
  CHECK(s.y == Approx(base.y).margin(1e-9));
  CHECK(s.yaw == Approx(base.yaw).margin(1e-9));
  TestType b;
  b.set_robot_geometry(r.geometry);
  kin::forward_kinematics(r.model, d, q);
  CHECK_FALSE(b.robot_hits_self(d.world_T_frame));
  // Self-collision is real: the right hand brought into the torso collides.
  VectorX bent = q;
  bent[r.model.idx_q("R_SHOULDER_P")] = -1.2;
  bent[r.model.idx_q("R_SHOULDER_R")] = 0.1;
  bent[r.model.idx_q("R_ELBOW_P")] = -2.4;
  bent[r.model.idx_q("R_SHOULDER_Y")] = 1.5;
  kin::forward_kinematics(r.model, d, bent);
  CHECK(b.robot_hits_self(d.world_T_frame));
}

TEST_CASE("the JVRC-1's grasp seeds cover both hands", "[jvrc1][seeds]") {
  std::size_t left = 0, right = 0;
  for (const auto& s : robot().seeds.seeds()) (s.hand_frame == jvrc1::left_hand_frame ? left : right)++;
  CHECK(left >= 20);
  CHECK(right >= 20);
}

TEST_CASE("the prioritized hierarchy behind Algorithm 1 solves the JVRC-1's far targets", "[jvrc1][ik]") {
  const jvrc1::Robot& r = robot();
  // The benchmark's fixed target set (benchmarks/data/, beside tests/).
  std::ifstream in(std::string(HTAMP_TEST_DATA_DIR) + "/../../benchmarks/data/jvrc1_ik_targets.json");
  REQUIRE(in.good());
  const nlohmann::json j = nlohmann::json::parse(in);
  ik::StanceConstraints c = r.fixed_feet(Pose2{});
  ik::WholeBodyIkData<kin::Model> d(r.model);
  ik::HierarchyFallbackData h;
  kin::Data kd(r.model);
  int alone = 0, with = 0, n = 0;
  for (const auto& t : j["right_palm_targets"]) {
    c.hand = ik::HandConstraint{r.r_hand, isometry_from_xyz_wxyz(t[0], t[1], t[2], t[3], t[4], t[5], t[6])};
    ++n;
    if (ik::solve_whole_body_ik_for_grasp(r.model, r.limbs, c, r.walk_ready_q, d)) ++alone;
    const auto q = ik::solve_grasp_ik_with_fallback(r.model, r.limbs, c, r.walk_ready_q, d, h);
    if (!q) continue;
    REQUIRE(ik::check_stance_constraints(r.model, kd, c, *q).ok());
    ++with;
  }
  REQUIRE(n == 200);
  CHECK(alone < 190);        // Algorithm 1 alone runs out of iterations on the far, high targets
  CHECK(with >= 198);        // with the hierarchy behind it, 99 %
}
