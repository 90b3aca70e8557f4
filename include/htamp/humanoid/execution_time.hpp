#pragma once
// How long a robot would take to carry out a plan: its footsteps at the robot's step duration,
// and its standing trajectories at the URDF's joint velocity limits. The cost a robot operator
// waits for, where the plan length counts actions of any size alike.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <variant>
#include <vector>

#include "htamp/io/plan.hpp"
#include "htamp/kinematics/model.hpp"

namespace htamp::humanoid {

struct ExecutionTime {
  double walking_s = 0;   ///< footsteps x the step duration
  double standing_s = 0;  ///< the standing trajectories (pick and place approach and depart, presses)
  double total() const { return walking_s + standing_s; }
};

/// Seconds from configuration a to b of `model` (q layout) with every 1-dof joint at most at its
/// velocity limit: the joint that must move furthest for its limit sets the time (the rule of
/// execution_time below; the floating base and unlimited joints are not timed).
inline double motion_seconds(const kin::Model& model, const VectorX& a, const VectorX& b) {
  double dt = 0;
  const VectorX& limit = model.velocity_limits();
  for (const kin::Joint& j : model.joints()) {
    if (j.nq != 1 || !(limit[j.idx_v] > 0) || !std::isfinite(limit[j.idx_v])) continue;
    dt = std::max(dt, std::abs(b[j.idx_q] - a[j.idx_q]) / limit[j.idx_v]);
  }
  return dt;
}

/// The execution time of a plan for `model` (its joints named as in plan.joint_names), with
/// `step_duration` seconds per footstep. Between two configurations of a trajectory, the joint
/// that must move furthest for its velocity limit sets the time (every joint at its limit, no
/// acceleration phase: a lower bound for the standing part). The floating base's own motion
/// between standing configurations (the balance shift, millimetres to centimetres) is not timed;
/// joints the model does not have, or without a velocity limit, are skipped.
inline ExecutionTime execution_time(const io::Plan& plan, const kin::Model& model, double step_duration) {
  ExecutionTime t;
  t.walking_s = static_cast<double>(plan.footsteps.size()) * step_duration;
  // Per column of joint_names: the velocity limit of that joint (infinity: not timed).
  std::vector<double> limit(plan.joint_names.size(), std::numeric_limits<double>::infinity());
  for (std::size_t k = 0; k < plan.joint_names.size(); ++k)
    if (model.has_joint(plan.joint_names[k]) && model.joint_id(plan.joint_names[k]) != 0) {
      const double v = model.velocity_limits()[model.idx_v(plan.joint_names[k])];
      if (v > 0) limit[k] = v;
    }
  const auto trajectory = [&](const io::Trajectory& traj) {
    for (std::size_t i = 1; i < traj.size(); ++i) {
      double dt = 0;
      const std::size_t n = std::min({traj[i].joints.size(), traj[i - 1].joints.size(), limit.size()});
      for (std::size_t k = 0; k < n; ++k)
        if (std::isfinite(limit[k])) dt = std::max(dt, std::abs(traj[i].joints[k] - traj[i - 1].joints[k]) / limit[k]);
      t.standing_s += dt;
    }
  };
  for (const io::Action& a : plan.actions)
    std::visit(
        [&](const auto& x) {
          if constexpr (requires { x.approach; }) {
            trajectory(x.approach);
            trajectory(x.depart);
          } else if constexpr (requires { x.trajectory; }) {
            trajectory(x.trajectory);
          }
        },
        a);
  return t;
}

}  // namespace htamp::humanoid
