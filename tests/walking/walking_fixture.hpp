#pragma once
// The DRC-HUBO set up for the walking tests: model, link geometry (with the pairs that touch at
// walk-ready allowed), leg and arm solvers, the bench stance, a stance helper.

#include <memory>

#include "htamp/collision/robot_geometry.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/kinematics/kinematics.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/walking/standing.hpp"

namespace htamp::walking_test {

struct Robot {
  drchubo::Robot hubo;  // the bundled robot: its solvers, frames and geometry
  const kin::Model& model = hubo.model;
  collision::RobotGeometry geometry = hubo.geometry;
  std::vector<walking::StandingLeg<drchubo::LegIk>> legs = walking::standing_legs(hubo);
  const drchubo::ArmIk* left_arm = hubo.left_arm.get();
  const drchubo::ArmIk* right_arm = hubo.right_arm.get();
  const ik::HumanoidLimbs<drchubo::LegIk, drchubo::ArmIk>& limbs = hubo.limbs;
  VectorX walk_ready = drchubo::walk_ready(model);  // the bench stance (arms forward), not walk_ready_q
  Index l_sole = hubo.l_sole, r_sole = hubo.r_sole, l_palm = hubo.l_palm, r_palm = hubo.r_palm;
  Index pelvis = hubo.pelvis, torso = hubo.torso;

  Isometry3 frame_at(const Eigen::Ref<const VectorX>& q, Index f) const {
    kin::Data d(model);
    kin::forward_kinematics(model, d, q);
    return kin::frame_placement(model, d, f);
  }

  /// Both soles fixed where they are in q, the hand `palm` at `target` (Algorithm 1's problem).
  ik::StanceConstraints fixed_feet_grasp(const Eigen::Ref<const VectorX>& q, Index palm,
                                         const Isometry3& target) const {
    ik::StanceConstraints c;
    for (const auto& l : legs)
      c.feet.push_back({l.sole_frame,
                        constraints::make_tsr(frame_at(q, l.sole_frame), Isometry3::Identity(),
                                              constraints::Bounds::Zero()),
                        l.sole});
    c.hand = ik::HandConstraint{palm, target, ik::axes::all};
    return c;
  }
};

}  // namespace htamp::walking_test
