#pragma once
// A small scenario for the validator's tests (a room with two tables, one block, a wall and a
// force field) and hand-made plans for it: one move with its footsteps, and a pick and place of
// the block at the start stance whose configurations come from the analytic arm IK.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/io/plan.hpp"
#include "htamp/io/scenario.hpp"
#include "instances.hpp"
#include "htamp/robots/drchubo/arm_ik.hpp"
#include "htamp/robots/drchubo/leg_ik.hpp"
#include "htamp/robots/drchubo/limb_chain.hpp"
#include "htamp/robots/drchubo/model.hpp"
#include "htamp/walking/footsteps.hpp"
#include "support/drchubo.hpp"

namespace validate_test {

using namespace htamp;

/// The palm at grasp, in the world: the walk-ready palm orientation, 15 cm further forward (the
/// block then clears the fingers at walk-ready).
inline Vector3 grasp_palm_position() { return {0.46, 0.2295, 0.80}; }
/// The block's centre relative to the palm position (world axes): in front of the palm, lower.
inline Vector3 palm_to_block() { return {0.03, 0.0, -0.03}; }

inline io::Scenario room_scenario() {
  io::Scenario s;
  s.name = "room";
  s.description = "validator tests: one block, two tables, a wall, a field";
  s.robot.model = "drchubo";
  s.robot.hand = io::Side::left;
  s.robot.start = {0, 0, 0};
  s.room.min = Vector2(-1.5, -1.5);
  s.room.max = Vector2(1.5, 1.5);
  s.obstacles.push_back({"wall", Vector3(0.1, 1.0, 2.0), {-0.7, 0.0, 0.0}});
  // Table A's top is where the block's bottom is when the palm holds it as above.
  const Vector3 block = grasp_palm_position() + palm_to_block();
  const double block_height = 0.12;
  s.tables.push_back({"A", Vector3(0.5, 0.8, block.z() - block_height / 2), {0.65, 0.2, 0.0}});
  s.tables.push_back({"B", Vector3(0.6, 0.4, 0.7), {-0.2, -1.0, 0.0}});
  s.objects.push_back({"block", Vector3(0.05, 0.05, block_height), "A",
                       {block.x() - 0.65, block.y() - 0.2, 0.0}, "blue"});
  s.buttons.push_back({"switch", Vector3(-1.0, 1.0, 1.0), io::ButtonState::Inactive});
  s.force_fields.push_back({"field", Vector3(0.6, 0.1, 2.0), {0.0, 0.9, 0.0}, true});
  s.wiring.push_back({"switch", {{}, {"field"}}, {{"field"}, {}}});
  s.goal.objects["block"] = "A";
  s.goal.force_fields["field"] = true;
  s.source = "<room>";
  return s;
}

/// The model, its joint names in q order, and configurations as plan entries.
struct Robot {
  kin::Model model = drchubo::load_model();
  std::vector<std::string> joint_names;
  VectorX walk_ready = drchubo::walk_ready(model);

  Robot() {
    for (kin::JointId j = 1; j < model.njoints(); ++j) joint_names.push_back(model.joint(j).name);
  }
  io::BodyConfiguration entry(const VectorX& q) const {
    io::BodyConfiguration c;
    c.base = {q[0], q[1], q[2], q[6], q[3], q[4], q[5]};
    for (kin::JointId j = 1; j < model.njoints(); ++j) c.joints.push_back(q[model.joint(j).idx_q]);
    return c;
  }
  Isometry3 palm(const VectorX& q) const {
    kin::Data d(model);
    kin::forward_kinematics(model, d, q);
    return d.world_T_frame[static_cast<std::size_t>(model.frame_id(drchubo::left_palm_frame))];
  }
  /// Walk-ready with the left palm at `world_T_palm` (the torso does not move: arm IK only).
  VectorX reaching(const Isometry3& world_T_palm) const {
    kin::Data d(model);
    kin::forward_kinematics(model, d, walk_ready);
    const Isometry3 torso = d.world_T_frame[static_cast<std::size_t>(model.frame_id(drchubo::torso_frame))];
    const drchubo::ArmIk arm(drchubo::arm_chain(model, drchubo::Side::left));
    drchubo::ArmIk::Configuration seed, sol;
    for (int i = 0; i < 7; ++i) seed[i] = walk_ready[model.idx_q(drchubo::left_arm_joints[static_cast<std::size_t>(i)])];
    HTAMP_CHECK(arm.solve_nearest(torso.inverse() * world_T_palm, seed, sol), "fixture: arm IK found nothing");
    VectorX q = walk_ready;
    for (int i = 0; i < 7; ++i) q[model.idx_q(drchubo::left_arm_joints[static_cast<std::size_t>(i)])] = sol[i];
    return q;
  }
  /// Joint-space straight line a -> b in steps of at most 0.05 rad (both ends included).
  io::Trajectory line(const VectorX& a, const VectorX& b) const {
    const double span = (b.tail(b.size() - 7) - a.tail(a.size() - 7)).cwiseAbs().maxCoeff();
    const int n = std::max(1, static_cast<int>(std::ceil(span / 0.05)));
    io::Trajectory t;
    for (int k = 0; k <= n; ++k) {
      VectorX q = a;
      q.tail(q.size() - 7) = a.tail(a.size() - 7) + (static_cast<double>(k) / n) * (b.tail(b.size() - 7) - a.tail(a.size() - 7));
      t.push_back(entry(q));
    }
    return t;
  }
};

inline const Robot& robot() {
  static const Robot r;
  return r;
}

/// validate_plan for the hand-made plans here, which start in the bench stance (forearms forward,
/// drchubo::walk_ready) rather than the planner's walking posture.
inline humanoid::ValidationReport validate_bench(const io::Scenario& s, const io::Plan& p,
                                                 humanoid::ValidateOptions o = {}) {
  o.start_posture = drchubo::walk_ready(robot().model);
  // As htamp-validate checks: the bundled robot, every pair through FCL's narrow phase.
  return humanoid::validate_plan<backends::FclBackend>(test::drchubo_robot(), s, p, o,
                                                       backends::FclBackend({backends::FclPairPolicy::FclOnly}));
}

inline io::Plan empty_plan(const io::Scenario& s) {
  io::Plan p;
  p.scenario = s.name;
  p.solved = true;
  p.strategy = "rrt";
  p.seed = 1;
  p.walking_geometry.box = std::array<double, 2>{0.5, 0.6};
  p.joint_names = robot().joint_names;
  p.final_state.robot = s.robot.start;
  for (const auto& o : s.objects) {
    const Isometry3 T = io::object_world_pose(s, o);
    const Pose2 pl = planar_of(T);
    p.final_state.objects[o.name] = {o.on, {pl.x, pl.y, T.translation().z(), pl.yaw}};
  }
  for (const auto& f : s.force_fields) p.final_state.force_fields[f.name] = f.enabled;
  for (const auto& b : s.buttons) p.final_state.buttons[b.name] = b.state;
  return p;
}

/// Appends a move along `route` with the footsteps walking::plan_footsteps makes for it.
inline void add_move(io::Plan& p, const std::vector<Pose2>& route) {
  p.actions.push_back(io::MoveAction{route.front(), route.back(), route});
  const auto steps = walking::plan_footsteps(route, drchubo::footstep_params(), [](walking::Foot, const Pose2&) { return true; });
  HTAMP_CHECK(steps.ok(), "fixture: footsteps: " + steps.failure);
  for (const walking::Footstep& f : steps.steps)
    p.footsteps.push_back({p.actions.size() - 1, f.foot, f.pose});
  p.final_state.robot = route.back();
}

/// A move to (-0.2, 0, 0) and back: valid.
inline io::Plan move_plan(const io::Scenario& s) {
  io::Plan p = empty_plan(s);
  add_move(p, {{0, 0, 0}, {-0.2, 0, 0}});
  add_move(p, {{-0.2, 0, 0}, {-0.1, 0.0, 0.2}, {0, 0, 0}});
  return p;
}

/// The palm poses a hand-made reach passes through: up from walk-ready, forward above the
/// table, down onto the target (the block hangs 9 cm below the palm and clears the table edge).
inline std::vector<Isometry3> reach_waypoints(const Isometry3& target) {
  const Robot& r = robot();
  Isometry3 up = r.palm(r.walk_ready), above = target;
  up.translation().z() = target.translation().z() + 0.1;
  above.translation().z() += 0.1;
  return {up, above};
}

/// walk-ready -> (waypoints) -> target configuration, each leg a joint-space line.
inline io::Trajectory reach(const Isometry3& target, VectorX& q_target) {
  const Robot& r = robot();
  q_target = r.reaching(target);
  io::Trajectory t;
  VectorX from = r.walk_ready;
  std::vector<VectorX> qs;
  for (const Isometry3& w : reach_waypoints(target)) qs.push_back(r.reaching(w));
  qs.push_back(q_target);
  for (const VectorX& q : qs) {
    io::Trajectory leg = r.line(from, q);
    t.insert(t.end(), leg.begin() + (t.empty() ? 0 : 1), leg.end());
    from = q;
  }
  return t;
}
inline io::Trajectory reversed(io::Trajectory t) {
  std::reverse(t.begin(), t.end());
  return t;
}

/// Pick the block from table A at the start stance, place it `place_dy` further left: valid.
inline io::Plan pick_place_plan(const io::Scenario& s, double place_dy = 0.08) {
  const Robot& r = robot();
  io::Plan p = empty_plan(s);
  const Isometry3 wr_palm = r.palm(r.walk_ready);
  Isometry3 palm1 = wr_palm;
  palm1.translation() = grasp_palm_position();
  Isometry3 block1 = Isometry3::Identity();
  block1.translation() = grasp_palm_position() + palm_to_block();
  const Isometry3 grasp = palm1.inverse() * block1;
  Isometry3 palm2 = palm1;
  palm2.translation().y() += place_dy;
  VectorX q1, q2;

  io::PickAction pick;
  pick.object = "block";
  pick.hand = io::Side::left;
  pick.stance = s.robot.start;
  pick.approach = reach(palm1, q1);
  pick.depart = reversed(pick.approach);
  const Isometry3 hp = r.palm(q1);
  const Quaternion hq(hp.linear());
  pick.hand_pose = {hp.translation().x(), hp.translation().y(), hp.translation().z(), hq.w(), hq.x(), hq.y(), hq.z()};
  const Quaternion gq(grasp.linear());
  pick.grasp = {grasp.translation().x(), grasp.translation().y(), grasp.translation().z(), gq.w(), gq.x(), gq.y(), gq.z()};
  p.actions.push_back(pick);

  io::PlaceAction place;
  place.object = "block";
  place.table = "A";
  place.stance = s.robot.start;
  place.approach = reach(palm2, q2);
  place.depart = reversed(place.approach);
  const Isometry3 b2 = r.palm(q2) * grasp;
  place.object_pose = {b2.translation().x(), b2.translation().y(), b2.translation().z(), planar_of(b2).yaw};
  p.actions.push_back(place);
  p.final_state.objects["block"] = {"A", place.object_pose};
  return p;
}

}  // namespace validate_test
