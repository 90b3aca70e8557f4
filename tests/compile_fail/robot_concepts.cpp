// Negative compile tests of the robot concepts (walking::walking_robot, humanoid::humanoid_robot),
// on a toy humanoid that is declared but never built: case 0 is the toy as it is, and must model
// both concepts (a second model beside the bundled robots); every other case takes one requirement
// away and must be rejected, naming the concept. tests/compile_fail/check.cmake compiles each case
// with -fsyntax-only.
#include <span>
#include <string_view>

#include "htamp/humanoid/concepts.hpp"
#include "htamp/walking/concepts.hpp"

#ifndef HTAMP_CASE
#define HTAMP_CASE 0
#endif

namespace toy {
using namespace htamp;

// A 6-dof closed-form limb: declarations are all a concept looks at.
template <int N>
struct Limb {
  static constexpr int num_joints = N, num_parameters = 0, max_solutions = 8;
  using Configuration = Eigen::Matrix<double, N, 1>;
  using Solutions = ik::LimbSolutions<N, max_solutions>;
  std::span<const Index, N> q_indices() const;
  int solve(const Isometry3&, double, Solutions&) const;
  double parameter_of(const Configuration&) const;
  bool solve_nearest(const Isometry3&, const Configuration&, Configuration&) const;
};

struct Humanoid {
#if HTAMP_CASE == 7  // humanoid_robot 1: an arm solver that is no analytic_limb_ik
  using ArmIk = int;
#else
  using ArmIk = Limb<6>;
#endif
  using LegIk = Limb<6>;
  kin::Model model;
  ik::HumanoidLimbs<LegIk, Limb<6>> limbs;
#if HTAMP_CASE == 3  // walking_robot 6: no link geometry
  int geometry = 0;
#else
  collision::RobotGeometry geometry;
#endif
  VectorX walk_ready_q;
  Index pelvis = 0;
#if HTAMP_CASE != 5  // humanoid_robot 6: no grasp seeds
  ik::SeedStore seeds;
#endif
#if HTAMP_CASE != 1  // walking_robot 4: no sole frames
  Index sole_frame(Side) const;
#endif
  constraints::SoleRectangle sole_rectangle(Side) const;
#if HTAMP_CASE == 2  // walking_robot 7: step limits of the wrong type
  int footstep_params() const;
#else
  walking::FootstepParams footstep_params() const;
#endif
  Index palm(Side) const;
  std::string_view palm_name(Side) const;
#if HTAMP_CASE == 6  // humanoid_robot 4: grasps of the wrong type
  double box_grasp_regions(const Vector3&) const;
#else
  humanoid::GraspRegions box_grasp_regions(const Vector3&) const;
#endif
  humanoid::HandLayout hand_layout(Side) const;
#if HTAMP_CASE != 4  // humanoid_robot 5: no press pose
  Isometry3 press_pose(const Vector3&, double) const;
#endif
  ik::StanceConstraints fixed_feet(const Pose2&) const;
  ik::StanceConstraints free_feet() const;
  Pose2 stance_of(kin::Data&, const VectorX&) const;
  VectorX walk_ready_at(const Pose2&) const;
  double walking_height() const;
  std::string_view name() const;
};

#if HTAMP_CASE <= 3
static_assert(walking::walking_robot<Humanoid>, "walking_robot");
#endif
static_assert(humanoid::humanoid_robot<Humanoid>, "humanoid_robot");
}  // namespace toy

int main() { return 0; }
