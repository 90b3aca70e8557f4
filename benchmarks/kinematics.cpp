// Kinematics microbenchmarks on the bundled DRC-HUBO (floating base + 30 joints, 56 frames):
// whole-body forward kinematics, one frame Jacobian, the CoM with its Jacobian.
// Ends with the figures fk_ns=, jacobian_ns=, com_jacobian_ns= (and the limb IK figures below).

#include <vector>

#include "htamp/kinematics/kinematics.hpp"
#include "htamp/robots/drchubo/arm_ik.hpp"  // limb IK block
#include "htamp/robots/drchubo/limb_chain.hpp"
#include "htamp/robots/drchubo/leg_ik.hpp"  // limb IK block
#include "htamp/robots/drchubo/model.hpp"
#include "support/report.hpp"

using namespace htamp;

namespace {

const kin::Model& model() {
  static const kin::Model m = drchubo::load_model();
  return m;
}

/// A fixed set of random configurations, cycled through so the branch predictor sees variety.
const std::vector<VectorX>& configurations() {
  static const std::vector<VectorX> qs = [] {
    Rng rng(1);
    std::vector<VectorX> v;
    for (int i = 0; i < 64; ++i) v.push_back(kin::random_configuration(model(), rng));
    return v;
  }();
  return qs;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const kin::Model& m = model();
  kin::Data d(m);
  const auto& qs = configurations();
  std::size_t i = 0;
  for (auto _ : state) {
    kin::forward_kinematics(m, d, qs[i++ & 63]);
    benchmark::DoNotOptimize(d.world_T_frame.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ForwardKinematics);

void BM_FrameJacobian(benchmark::State& state) {
  const kin::Model& m = model();
  kin::Data d(m);
  kin::forward_kinematics(m, d, configurations()[0]);
  const kin::FrameId palm = m.frame_id(drchubo::right_palm_frame);
  Matrix6X J(6, m.nv());
  for (auto _ : state) {
    kin::frame_jacobian(m, d, palm, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FrameJacobian);

void BM_ComWithJacobian(benchmark::State& state) {
  const kin::Model& m = model();
  kin::Data d(m);
  kin::forward_kinematics(m, d, configurations()[0]);
  Matrix3X J(3, m.nv());
  for (auto _ : state) {
    kin::center_of_mass(m, d);
    kin::com_jacobian(m, d, J);
    benchmark::DoNotOptimize(J.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_ComWithJacobian);

// --- analytic limb IK (robots/drchubo/leg_ik.hpp, arm_ik.hpp); owner: limb IK ---
// Targets: FK of 1024 random in-limit limb configurations (fixed seed), cycled through.
// BM_LegIk: one leg solve, all branches. BM_ArmIk: one arm solve at the target's own shoulder yaw,
// all branches. BM_ArmIkNearest: the nearest-to-seed search (9 shoulder-yaw samples by default).

template <int N>
struct LimbTargets {
  std::vector<Eigen::Matrix<double, N, 1>> q;
  std::vector<Isometry3> T;
};

template <int N>
LimbTargets<N> limb_targets(const ik::LimbChain& chain, std::uint64_t seed) {
  Rng rng(seed);
  LimbTargets<N> t;
  for (int k = 0; k < 1024; ++k) {
    Eigen::Matrix<double, N, 1> q;
    for (int i = 0; i < N; ++i)
      q[i] = uniform(rng, chain.joints[static_cast<std::size_t>(i)].lower,
                     chain.joints[static_cast<std::size_t>(i)].upper);
    t.q.push_back(q);
    t.T.push_back(ik::limb_forward(chain, q));
  }
  return t;
}

void BM_LegIk(benchmark::State& state) {
  const ik::LimbChain chain = drchubo::leg_chain(model(), drchubo::Side::left);
  const drchubo::LegIk ik(chain);
  const auto targets = limb_targets<6>(chain, 2);
  drchubo::LegIk::Solutions sols;
  std::size_t i = 0, none = 0;
  for (auto _ : state) {
    none += ik.solve(targets.T[i], sols) == 0;
    benchmark::DoNotOptimize(sols);
    i = (i + 1) & 1023;
  }
  if (none) state.SkipWithError("a reachable leg target had no solution");
}
BENCHMARK(BM_LegIk);

void BM_ArmIk(benchmark::State& state) {
  const ik::LimbChain chain = drchubo::arm_chain(model(), drchubo::Side::left);
  const drchubo::ArmIk ik(chain);
  const auto targets = limb_targets<7>(chain, 3);
  drchubo::ArmIk::Solutions sols;
  std::size_t i = 0, none = 0;
  for (auto _ : state) {
    none += ik.solve(targets.T[i], ik.parameter_of(targets.q[i]), sols) == 0;
    benchmark::DoNotOptimize(sols);
    i = (i + 1) & 1023;
  }
  if (none) state.SkipWithError("a reachable arm target had no solution");
}
BENCHMARK(BM_ArmIk);

void BM_ArmIkNearest(benchmark::State& state) {
  const ik::LimbChain chain = drchubo::arm_chain(model(), drchubo::Side::left);
  const drchubo::ArmIk ik(chain);
  const auto targets = limb_targets<7>(chain, 4);
  drchubo::ArmIk::Configuration q;
  std::size_t i = 0, none = 0;
  for (auto _ : state) {
    none += !ik.solve_nearest(targets.T[i], targets.q[i], q);
    benchmark::DoNotOptimize(q);
    i = (i + 1) & 1023;
  }
  if (none) state.SkipWithError("a reachable arm target had no solution");
}
BENCHMARK(BM_ArmIkNearest);

// --- end of the limb IK block ---

}  // namespace

int main(int argc, char** argv) {
  const bench::RecordingReporter r = bench::run_registered(argc, argv);
  bench::figure("fk_ns", r.ns("BM_ForwardKinematics"));
  bench::figure("jacobian_ns", r.ns("BM_FrameJacobian"));
  bench::figure("com_jacobian_ns", r.ns("BM_ComWithJacobian"));
  // --- limb IK figures (owner: limb IK) ---
  bench::figure("leg_ik_ns", r.ns("BM_LegIk"));
  bench::figure("arm_ik_ns", r.ns("BM_ArmIk"));
  bench::figure("arm_ik_nearest_ns", r.ns("BM_ArmIkNearest"));
  return 0;
}
