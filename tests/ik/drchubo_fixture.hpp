#pragma once
// The DRC-HUBO set up for the whole-body IK: model, limb solvers bound to the model's frames, the
// walk-ready stance and stance constraints (fixed feet or free on the ground). Shared by the ik
// tests and benchmarks/ik.cpp.

#include <cstdio>
#include <memory>
#include <tuple>
#include <string_view>

#include "htamp/constraints/tsr.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/ik/localized_ik.hpp"
#include "htamp/ik/grasp_seeds.hpp"
#include "htamp/ik/seed_store.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/kinematics/kinematics.hpp"
#include "htamp/robots/drchubo/arm_ik.hpp"
#include "htamp/robots/drchubo/leg_ik.hpp"
#include "htamp/robots/drchubo/limb_chain.hpp"
#include "htamp/robots/drchubo/model.hpp"

namespace htamp::ik_test {

/// A limb chain read off the kinematic model (so that q_indices are the model's).
template <std::size_t N>
ik::LimbChain chain_from_model(const kin::Model& m, std::string_view base_frame,
                                    const std::array<std::string_view, N>& joints,
                                    std::string_view tip_frame) {
  ik::LimbChain c;
  c.base_frame = std::string(base_frame);
  c.tip_frame = std::string(tip_frame);
  const kin::Frame& base = m.frame(m.frame_id(base_frame));
  kin::JointId prev = base.parent;
  Isometry3 prev_T_chainframe = base.joint_T_frame;  // the limb base in the previous joint's frame
  for (std::size_t i = 0; i < N; ++i) {
    const kin::Joint& j = m.joint(m.joint_id(joints[i]));
    HTAMP_CHECK(j.parent == prev, "chain_from_model: joint " + j.name + " does not follow");
    ik::LimbJoint lj;
    lj.name = j.name;
    lj.parent_T_joint = (i == 0 ? prev_T_chainframe.inverse() : Isometry3::Identity()) * j.parent_T_joint;
    lj.axis = j.axis;
    lj.lower = j.lower;
    lj.upper = j.upper;
    lj.q_index = j.idx_q;
    c.joints.push_back(lj);
    prev = m.joint_id(joints[i]);
  }
  const kin::Frame& tip = m.frame(m.frame_id(tip_frame));
  HTAMP_CHECK(tip.parent == prev, "chain_from_model: tip frame not on the last joint");
  c.last_T_tip = tip.joint_T_frame;
  return c;
}

inline constraints::SoleRectangle sole_of(const drchubo::SoleRectangle& r) {
  return {r.x_min, r.x_max, r.y_min, r.y_max};
}

struct DrcHubo {
  kin::Model model;
  std::unique_ptr<drchubo::LegIk> left_leg, right_leg;
  std::unique_ptr<drchubo::ArmIk> left_arm, right_arm;
  ik::HumanoidLimbs<drchubo::LegIk, drchubo::ArmIk> limbs;
  VectorX stance;
  Index l_sole = 0, r_sole = 0, l_palm = 0, r_palm = 0, pelvis = 0, torso = 0;

  DrcHubo() : model(drchubo::load_model()) {
    const auto& m = model;
    l_sole = m.frame_id(drchubo::left_sole_frame);
    r_sole = m.frame_id(drchubo::right_sole_frame);
    l_palm = m.frame_id(drchubo::left_palm_frame);
    r_palm = m.frame_id(drchubo::right_palm_frame);
    pelvis = m.frame_id(drchubo::pelvis_frame);
    torso = m.frame_id(drchubo::torso_frame);
    left_leg = std::make_unique<drchubo::LegIk>(
        chain_from_model(m, drchubo::pelvis_frame, drchubo::left_leg_joints, drchubo::left_sole_frame));
    right_leg = std::make_unique<drchubo::LegIk>(
        chain_from_model(m, drchubo::pelvis_frame, drchubo::right_leg_joints, drchubo::right_sole_frame));
    left_arm = std::make_unique<drchubo::ArmIk>(
        chain_from_model(m, drchubo::torso_frame, drchubo::left_arm_joints, drchubo::left_palm_frame));
    right_arm = std::make_unique<drchubo::ArmIk>(
        chain_from_model(m, drchubo::torso_frame, drchubo::right_arm_joints, drchubo::right_palm_frame));
    limbs.legs = {{left_leg.get(), pelvis, l_sole}, {right_leg.get(), pelvis, r_sole}};
    limbs.arms = {{left_arm.get(), torso, l_palm}, {right_arm.get(), torso, r_palm}};
    stance = drchubo::walk_ready(model);
  }

  Isometry3 frame_at(const VectorX& q, Index f) const {
    kin::Data d(model);
    kin::forward_kinematics(model, d, q);
    return kin::frame_placement(model, d, f);
  }

  /// Both feet fixed at their poses in q.
  ik::StanceConstraints fixed_feet(const VectorX& q) const {
    ik::StanceConstraints c;
    c.feet.push_back({l_sole, constraints::make_tsr(frame_at(q, l_sole), Isometry3::Identity(),
                                                    constraints::Bounds::Zero()),
                      sole_of(drchubo::left_sole_rectangle)});
    c.feet.push_back({r_sole, constraints::make_tsr(frame_at(q, r_sole), Isometry3::Identity(),
                                                    constraints::Bounds::Zero()),
                      sole_of(drchubo::right_sole_rectangle)});
    return c;
  }
  ik::StanceConstraints fixed_feet(const Isometry3& left, const Isometry3& right) const {
    ik::StanceConstraints c;
    c.feet.push_back({l_sole, constraints::make_tsr(left, Isometry3::Identity(), constraints::Bounds::Zero()),
                      sole_of(drchubo::left_sole_rectangle)});
    c.feet.push_back({r_sole, constraints::make_tsr(right, Isometry3::Identity(), constraints::Bounds::Zero()),
                      sole_of(drchubo::right_sole_rectangle)});
    return c;
  }
  /// Both feet anywhere flat on z = 0 (x, y, yaw free): the grasping configurations of the paper.
  ik::StanceConstraints free_feet() const {
    constraints::Bounds b = constraints::Bounds::Zero();
    const double inf = std::numeric_limits<double>::infinity();
    for (int i : {0, 1, 5}) {
      b(i, 0) = -inf;
      b(i, 1) = inf;
    }
    ik::StanceConstraints c;
    c.feet.push_back({l_sole, constraints::make_tsr(Isometry3::Identity(), Isometry3::Identity(), b),
                      sole_of(drchubo::left_sole_rectangle)});
    c.feet.push_back({r_sole, constraints::make_tsr(Isometry3::Identity(), Isometry3::Identity(), b),
                      sole_of(drchubo::right_sole_rectangle)});
    return c;
  }
};

}  // namespace htamp::ik_test

namespace htamp::ik_test {

/// The bundled-seed grid of the DRC-HUBO (the paper's Fig. 5): left- and right-handed grasps at
/// table heights 1.1 m down to 0.6 m, the palm 0.35 m ahead and 0.25 m to its side, held as at the
/// walk-ready stance.
inline std::vector<ik::GraspSeedSpec> drchubo_seed_specs(const DrcHubo& r) {
  std::vector<ik::GraspSeedSpec> specs;
  const Isometry3 planar = planar_of(r.frame_at(r.stance, r.pelvis)).to_isometry();
  for (const auto& [hand, frame, side] :
       {std::tuple{"right", r.r_palm, -1.0}, std::tuple{"left", r.l_palm, 1.0}}) {
    const Isometry3 planar_T_palm0 = planar.inverse() * r.frame_at(r.stance, frame);
    for (int k = 0; k <= 5; ++k) {
      const double h = 1.1 - 0.1 * k;
      Isometry3 T = planar_T_palm0;
      T.translation() = Vector3(0.35, 0.25 * side, h);
      char name[64];
      std::snprintf(name, sizeof name, "%s_%.2f", hand, h);
      specs.push_back({name, std::string(r.model.frame(frame).name), T});
    }
  }
  return specs;
}

inline ik::SeedStore drchubo_seeds(const DrcHubo& r) {
  ik::WholeBodyIkData<kin::Model> d(r.model);
  return ik::make_grasp_seeds(r.model, r.limbs, r.free_feet(), r.pelvis, r.stance, drchubo_seed_specs(r), d);
}

/// The DRC-HUBO of the IK tests, built once per process.
inline const DrcHubo& robot() {
  static const DrcHubo r;
  return r;
}

}  // namespace htamp::ik_test
