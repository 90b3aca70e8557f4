// The DLS step and the prioritized hierarchy: closed forms, null-space priority, joint limits,
// no allocation per iteration; on the toy planar arm and on the DRC-HUBO.

#include <atomic>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <new>

#include "drchubo_fixture.hpp"
#include "htamp/ik/solve.hpp"
#include "toy_planar_arm.hpp"

using namespace htamp;
using htamp::ik_test::PlanarArm;

#include "support/allocation_counter.hpp"  // the "allocation-free" test counts this binary's allocations

TEST_CASE("dls_step equals (J^T J + lambda I)^-1 J^T dx", "[ik][dls]") {
  Rng rng(1);
  MatrixX J(4, 9);
  for (Index i = 0; i < J.size(); ++i) J.data()[i] = normal(rng);
  VectorX dx(4);
  for (Index i = 0; i < 4; ++i) dx[i] = normal(rng);
  ik::DlsParams p{0.05, 0.7, 1e-9};
  ik::DlsWorkspace ws(4);
  VectorX dq(9);
  ik::dls_step(J, dx, p, ws, dq);
  const MatrixX A = J.transpose() * J + p.damping * MatrixX::Identity(9, 9);
  const VectorX expected = p.gain * A.ldlt().solve(J.transpose() * dx);
  CHECK((dq - expected).norm() < 1e-10);
}

TEST_CASE("Hierarchy: a lower level moves only in the null space of the higher one", "[ik][dls]") {
  Rng rng(2);
  const Index n = 7;
  MatrixX J0(3, n), J1(2, n);
  for (Index i = 0; i < J0.size(); ++i) J0.data()[i] = normal(rng);
  for (Index i = 0; i < J1.size(); ++i) J1.data()[i] = normal(rng);
  VectorX e0 = VectorX::Zero(3), e1(2);
  e1 << 1.0, -2.0;
  ik::DlsHierarchy h({3, 2}, n);
  ik::DlsParams p{1e-12, 1.0, 1e-9};
  MatrixX N = MatrixX::Identity(n, n);
  VectorX dq = VectorX::Zero(n);
  h.add_level(0, J0, e0, p, N, dq);
  h.add_level(1, J1, e1, p, N, dq);
  CHECK((J0 * dq).norm() < 1e-9);       // level 0 untouched
  CHECK((J1 * dq - e1).norm() < 1e-6);  // level 1 met (7 - 3 >= 2 DOF left)
  CHECK((J0 * N).norm() < 1e-9);
  CHECK((J1 * N).norm() < 1e-9);
}

TEST_CASE("Toy planar arm: tip position with a posture below it", "[ik][dls][toy]") {
  const PlanarArm arm(4, 0.5, 2.5);
  PlanarArm::Data data(arm);
  ik::IkProblem prob;
  ik::FrameTask tip{0, Isometry3::Identity(), ik::axes::lin_x | ik::axes::lin_y};
  tip.world_T_target.translation() = Vector3(1.2, 0.6, 0);
  ik::PostureTask posture{VectorX::Zero(4), VectorX::Constant(4, 0.1)};
  prob.levels = {{{tip}}, {{posture}}};
  ik::IkData ws(arm, prob);
  VectorX q = VectorX::Constant(4, 0.3);
  const auto res = ik::solve_ik(arm, data, prob, ws, q);
  CHECK(res.converged);
  forward_kinematics(arm, data, q);
  CHECK((data.tip.translation() - tip.world_T_target.translation()).norm() < 1e-6);
  CHECK((q.array().abs() <= 2.5).all());
}

TEST_CASE("Toy planar arm: unreachable target does not converge, limits hold", "[ik][dls][toy]") {
  const PlanarArm arm(3, 0.5, 1.0);
  PlanarArm::Data data(arm);
  ik::IkProblem prob;
  ik::FrameTask tip{0, Isometry3::Identity(), ik::axes::lin_x | ik::axes::lin_y};
  tip.world_T_target.translation() = Vector3(-1.0, -0.3, 0);  // behind: needs > 1 rad joints
  prob.levels = {{{tip}}};
  ik::IkData ws(arm, prob);
  VectorX q = VectorX::Zero(3);
  ik::IkParams p;
  p.max_iterations = 200;
  const auto res = ik::solve_ik(arm, data, prob, ws, q, p);
  CHECK_FALSE(res.converged);
  CHECK((q.array().abs() <= 1.0 + 1e-12).all());
}

TEST_CASE("Toy planar arm: CoM task", "[ik][dls][toy]") {
  const PlanarArm arm(4, 0.5, 3.0);
  PlanarArm::Data data(arm);
  ik::IkProblem prob;
  prob.levels = {{{ik::ComTask{Vector2(0.3, 0.4)}}}};
  ik::IkData ws(arm, prob);
  VectorX q = VectorX::Constant(4, 0.2);
  CHECK(ik::solve_ik(arm, data, prob, ws, q).converged);
  forward_kinematics(arm, data, q);
  CHECK((center_of_mass(arm, data).head<2>() - Vector2(0.3, 0.4)).norm() < 1e-5);
}

TEST_CASE("solve_ik allocates nothing per iteration", "[ik][dls][toy]") {
  const PlanarArm arm(5, 0.4, 2.5);
  PlanarArm::Data data(arm);
  ik::IkProblem prob;
  ik::FrameTask tip{0, Isometry3::Identity(), ik::axes::lin_x | ik::axes::lin_y | ik::axes::ang_z};
  tip.world_T_target.translation() = Vector3(0.9, 0.9, 0);
  prob.levels = {{{tip}}, {{ik::ComTask{Vector2(0.3, 0.3)}}}};
  ik::IkData ws(arm, prob);
  VectorX q = VectorX::Constant(5, 0.1);
  ik::IkParams p;
  p.max_iterations = 50;
  const long before = htamp_test::allocations();
  const auto res = ik::solve_ik(arm, data, prob, ws, q, p);
  const long after = htamp_test::allocations();
  CHECK(res.iterations > 1);
  CHECK(after - before == 0);
}

TEST_CASE("DRC-HUBO: pure DLS hierarchy, feet > CoM > hand > posture", "[ik][dls][drchubo]") {
  const ik_test::DrcHubo r;
  kin::Data data(r.model);
  const Isometry3 lf = r.frame_at(r.stance, r.l_sole), rf = r.frame_at(r.stance, r.r_sole);
  Isometry3 hand = r.frame_at(r.stance, r.r_palm);
  hand.translation() += Vector3(0.08, -0.05, 0.06);
  ik::IkProblem prob;
  prob.levels = {{{ik::FrameTask{r.l_sole, lf}, ik::FrameTask{r.r_sole, rf}}},
                 {{ik::ComTask{Vector2(0.0, 0.0)}}},
                 {{ik::FrameTask{r.r_palm, hand}}}};
  VectorX w = VectorX::Constant(r.model.nv(), 0.01);
  w.head<6>().setZero();
  prob.levels.push_back({{ik::PostureTask{r.stance, w}}});
  ik::IkData ws(r.model, prob);
  VectorX q = r.stance;
  ik::IkParams p;
  p.max_iterations = 200;
  p.com_tolerance = 1e-4;
  const auto res = ik::solve_ik(r.model, data, prob, ws, q, p);
  CHECK(res.converged);
  ik::StanceConstraints c = r.fixed_feet(lf, rf);
  c.hand = ik::HandConstraint{r.r_palm, hand};
  kin::Data kd(r.model);
  const auto rep = ik::check_stance_constraints(r.model, kd, c, q);
  INFO(rep.describe());
  CHECK(rep.ok());
}
