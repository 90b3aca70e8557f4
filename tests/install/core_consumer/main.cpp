// A downstream program on htamp::core alone: a three-joint arm built with kin::ModelBuilder, its tip
// driven to a target by the damped-least-squares step of the IK, with the planning, task and
// collision headers compiled in as well.
#include <cstdio>

#include <htamp/backends/primitive/backend.hpp>
#include <htamp/collision/concepts.hpp>
#include <htamp/constraints/constraints.hpp>
#include <htamp/ik/solve.hpp>
#include <htamp/kinematics/kinematics.hpp>
#include <htamp/planning/planning.hpp>
#include <htamp/task/task.hpp>

int main() {
  using namespace htamp;
  kin::ModelBuilder b(kin::RootJoint::Fixed, "arm");
  kin::JointId parent = 0;
  for (int i = 0; i < 3; ++i) {
    Isometry3 T = Isometry3::Identity();
    T.translation().x() = i == 0 ? 0.0 : 0.4;
    parent = b.add_joint("j" + std::to_string(i), kin::JointType::Revolute, parent, T, Vector3::UnitZ(), -3.0, 3.0);
    b.add_inertia(parent, {1.0, Vector3(0.2, 0, 0), Matrix3::Zero()});
  }
  Isometry3 E = Isometry3::Identity();
  E.translation().x() = 0.4;
  b.add_frame("tip", parent, E);
  const kin::Model model = b.build();
  kin::Data data(model);
  const Index tip = model.frame_id("tip");

  const Vector3 target(0.5, 0.6, 0.0);
  VectorX q = VectorX::Constant(3, 0.3);
  Matrix6X J(6, 3);
  ik::DlsWorkspace ws(3);
  VectorX dq(3);
  for (int it = 0; it < 200; ++it) {
    forward_kinematics(model, data, q);
    frame_jacobian(model, data, tip, J);
    const Vector3 e = target - frame_placement(model, data, tip).translation();
    if (e.norm() < 1e-9) break;
    const MatrixX Jp = J.topRows(3);
    ik::dls_step(Jp, e, ik::DlsParams{1e-6, 1.0, 1e-9}, ws, dq);
    q += dq;
  }
  forward_kinematics(model, data, q);
  const double err = (target - frame_placement(model, data, tip).translation()).norm();
  std::printf("core consumer: %d joints, tip error after DLS %.2e m\n", static_cast<int>(model.nq()), err);
  return err < 1e-6 ? 0 : 1;
}
