// Whole-body IK benchmarks.
//   bench_ik [--targets FILE] [--grasps N] [google-benchmark options]
//   bench_ik --robot jvrc1 [--targets FILE] [--generate FILE]
// The JVRC-1 runs part 1 on benchmarks/data/jvrc1_ik_targets.json (or FILE): 200 right-gripper
// targets from random torso and right-arm joints drawn uniformly within their URDF limits, legs at
// walk-ready, kept when collision-free (the robot's hulls, FCL) and the gripper is >= 0.20 m ahead
// of the pelvis. --generate FILE writes that set anew (seed 2016).
// 1. Fixed feet: 200 right-palm targets (FILE: the fixed target set of docs/ik.md, or, without
//    --targets, 200 generated the same way: FK of random right-arm configurations from the stance,
//    kept when the palm is >= 0.20 m ahead of the pelvis). One cold Algorithm 1 from the stance per
//    target. Figures ik_fixed_feet_success / _median_us / _p90_us.
// 2. Free feet: Algorithm 2 over N (default 1000) grasp targets, hand heights 0.6-1.1 m, all around
//    the robot within 0.9 m, a side-grasp palm orientation turned by a random yaw, alternating hands.
//    Figures ik_grasp_success / _median_us / _p90_us and a count of failures by constraint.

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../tests/ik/drchubo_fixture.hpp"
#include "htamp/backends/fcl/backend.hpp"
#include "htamp/ik/hierarchy_fallback.hpp"
#include "htamp/robots/jvrc1/robot.hpp"
#include "programs.hpp"
#include "support/report.hpp"

using namespace htamp;
using htamp::ik_test::DrcHubo;

namespace {

struct FixedFeetProblem {
  VectorX stance;
  Isometry3 left, right;
  std::vector<Isometry3> targets;
  std::string source;
};

Isometry3 pose_of(const nlohmann::json& a) {
  return isometry_from_xyz_wxyz(a[0], a[1], a[2], a[3], a[4], a[5], a[6]);
}

FixedFeetProblem load_problem(const DrcHubo& r, const std::string& path) {
  std::ifstream in(path);
  HTAMP_CHECK(static_cast<bool>(in), "bench_ik: cannot open " + path);
  const nlohmann::json j = nlohmann::json::parse(in);
  FixedFeetProblem p;
  p.source = path;
  p.stance = r.stance;
  for (const auto& [name, value] : j["stance_joints"].items()) p.stance[r.model.idx_q(name)] = value.get<double>();
  const Isometry3 pelvis = pose_of(j["pelvis"]);
  const Quaternion qp(pelvis.linear());
  p.stance.head<3>() = pelvis.translation();
  p.stance.segment<4>(3) << qp.x(), qp.y(), qp.z(), qp.w();
  p.left = pose_of(j["left_sole"]);
  p.right = pose_of(j["right_sole"]);
  for (const auto& t : j["right_palm_targets"]) p.targets.push_back(pose_of(t));
  return p;
}

FixedFeetProblem generate_problem(const DrcHubo& r, int n, Rng& rng) {
  FixedFeetProblem p;
  p.source = "generated";
  p.stance = r.stance;
  p.left = r.frame_at(r.stance, r.l_sole);
  p.right = r.frame_at(r.stance, r.r_sole);
  kin::Data d(r.model);
  while (static_cast<int>(p.targets.size()) < n) {
    VectorX q = r.stance;
    for (Index iq : r.right_arm->q_indices())
      q[iq] = uniform(rng, r.model.lower_limits()[iq], r.model.upper_limits()[iq]);
    kin::forward_kinematics(r.model, d, q);
    const Isometry3 palm = kin::frame_placement(r.model, d, r.r_palm);
    const Isometry3 pelvis = kin::frame_placement(r.model, d, r.pelvis);
    if ((pelvis.inverse() * palm).translation().x() >= 0.20) p.targets.push_back(palm);
  }
  return p;
}

double us_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
}

const DrcHubo& robot() {
  static const DrcHubo r;
  return r;
}

void BM_alg1_fixed_feet(benchmark::State& state) {
  const DrcHubo& r = robot();
  ik::WholeBodyIkData<kin::Model> d(r.model);
  ik::StanceConstraints c = r.fixed_feet(r.stance);
  Isometry3 T = r.frame_at(r.stance, r.r_palm);
  T.translation() += Vector3(0.1, -0.05, 0.05);
  c.hand = ik::HandConstraint{r.r_palm, T};
  for (auto _ : state) benchmark::DoNotOptimize(ik::solve_whole_body_ik_for_grasp(r.model, r.limbs, c, r.stance, d));
}
BENCHMARK(BM_alg1_fixed_feet);

void BM_forward_kinematics(benchmark::State& state) {
  const DrcHubo& r = robot();
  kin::Data d(r.model);
  for (auto _ : state) {
    kin::forward_kinematics(r.model, d, r.stance);
    benchmark::DoNotOptimize(d.world_T_frame[0]);
  }
}
BENCHMARK(BM_forward_kinematics);

nlohmann::json pose_json(const Isometry3& T) {
  const Quaternion q(T.linear());
  return {T.translation().x(), T.translation().y(), T.translation().z(), q.w(), q.x(), q.y(), q.z()};
}

/// The JVRC-1's fixed-feet target set: written to `path` (the generator), in the format of the
/// shared DRC-HUBO set.
void generate_jvrc1_targets(const std::string& path) {
  const jvrc1::Robot& r = instances::bundled_jvrc1();
  backends::FclBackend fcl;
  fcl.set_robot_geometry(r.geometry);
  kin::Data d(r.model);
  Rng rng(2016);
  const VectorX stance = r.walk_ready_q;
  kin::forward_kinematics(r.model, d, stance);
  nlohmann::json j;
  j["format"] = "htamp-ik-targets/1";
  j["about"] = "JVRC-1 right-gripper world poses (gripper surface of rsdf/r_wrist.rsdf) reachable with both soles at "
               "their walk-ready stance poses: forward kinematics of torso (WAIST_Y, WAIST_P, WAIST_R) and right-arm "
               "joints drawn uniformly within their URDF limits, legs at walk-ready, kept when free of self-collision "
               "(the links' convex hulls, FCL) and the gripper is >= 0.20 m ahead of the pelvis. Generated by "
               "bench_ik --robot jvrc1 --generate (seed 2016).";
  j["pelvis"] = pose_json(kin::frame_placement(r.model, d, r.pelvis));
  j["left_sole"] = pose_json(kin::frame_placement(r.model, d, r.l_sole));
  j["right_sole"] = pose_json(kin::frame_placement(r.model, d, r.r_sole));
  nlohmann::json joints = nlohmann::json::object();
  for (const kin::Joint& jt : r.model.joints())
    if (jt.nq == 1) joints[jt.name] = stance[jt.idx_q];
  j["stance_joints"] = joints;
  std::vector<Index> moved(r.right_arm->q_indices().begin(), r.right_arm->q_indices().end());
  for (const std::string_view n : jvrc1::torso_joints) moved.push_back(r.model.idx_q(n));
  nlohmann::json targets = nlohmann::json::array();
  while (targets.size() < 200) {
    VectorX q = stance;
    for (const Index i : moved) q[i] = uniform(rng, r.model.lower_limits()[i], r.model.upper_limits()[i]);
    kin::forward_kinematics(r.model, d, q);
    if (fcl.robot_hits_self(d.world_T_frame)) continue;
    const Isometry3 hand = kin::frame_placement(r.model, d, r.r_hand);
    if ((kin::frame_placement(r.model, d, r.pelvis).inverse() * hand).translation().x() < 0.20) continue;
    targets.push_back(pose_json(hand));
  }
  j["right_palm_targets"] = targets;
  std::ofstream(path) << j.dump(1) << "\n";
  std::printf("wrote %zu targets to %s\n", targets.size(), path.c_str());
}

/// Part 1 for the JVRC-1: one cold Algorithm 1 from walk-ready per target, both soles fixed.
int run_jvrc1(const std::string& targets_file) {
  const jvrc1::Robot& r = instances::bundled_jvrc1();
  std::ifstream in(targets_file);
  if (!in) {
    std::fprintf(stderr, "bench_ik: cannot open %s\n", targets_file.c_str());
    return 2;
  }
  const nlohmann::json j = nlohmann::json::parse(in);
  VectorX stance = r.walk_ready_q;
  for (const auto& [name, value] : j["stance_joints"].items()) stance[r.model.idx_q(name)] = value.get<double>();
  ik::StanceConstraints c;
  const auto feet = r.fixed_feet(Pose2{});
  c.feet = feet.feet;
  c.feet[0].region = constraints::make_tsr(pose_of(j["left_sole"]), Isometry3::Identity(), constraints::Bounds::Zero());
  c.feet[1].region = constraints::make_tsr(pose_of(j["right_sole"]), Isometry3::Identity(), constraints::Bounds::Zero());
  ik::WholeBodyIkData<kin::Model> d(r.model);
  ik::HierarchyFallbackData h;
  bench::figure("ik_robot", "jvrc1");
  bench::figure("ik_fixed_feet_targets", targets_file);
  // The pipeline's solve (Algorithm 1, the prioritized hierarchy behind it), then Algorithm 1 alone.
  for (const bool fallback : {true, false}) {
    std::vector<double> times;
    std::map<std::string, int> why;
    int solved = 0, n = 0;
    for (const auto& t : j["right_palm_targets"]) {
      c.hand = ik::HandConstraint{r.r_hand, pose_of(t)};
      const auto t0 = std::chrono::steady_clock::now();
      const auto q = fallback ? ik::solve_grasp_ik_with_fallback(r.model, r.limbs, c, stance, d, h)
                              : ik::solve_whole_body_ik_for_grasp(r.model, r.limbs, c, stance, d);
      times.push_back(us_since(t0));
      ++n;
      if (q) ++solved;
      else ++why[ik::to_string(d.stats.report.failure)];
    }
    const std::string pf = fallback ? "ik_fixed_feet" : "ik_fixed_feet_alg1_only";
    if (fallback) bench::figure("ik_fixed_feet_count", static_cast<double>(n));
    bench::figure((pf + "_success").c_str(), static_cast<double>(solved) / n);
    bench::figure((pf + "_median_us").c_str(), bench::median(times));
    bench::figure((pf + "_p90_us").c_str(), bench::quantile(times, 0.9));
    for (const auto& [k, v] : why) std::printf("%s_failures_%s=%d\n", pf.c_str(), k.c_str(), v);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string targets_file, robot_name = "drchubo", generate;
  int n_grasps = 1000;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--targets") && i + 1 < argc) targets_file = argv[++i];
    else if (!std::strcmp(argv[i], "--grasps") && i + 1 < argc) n_grasps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--robot") && i + 1 < argc) robot_name = argv[++i];
    else if (!std::strcmp(argv[i], "--generate") && i + 1 < argc) generate = argv[++i];
    else rest.push_back(argv[i]);
  }
  if (robot_name == "jvrc1") {
    if (!generate.empty()) {
      generate_jvrc1_targets(generate);
      return 0;
    }
    return run_jvrc1(targets_file.empty() ? std::string(HTAMP_SOURCE_DIR) + "/benchmarks/data/jvrc1_ik_targets.json" : targets_file);
  }
  if (robot_name != "drchubo" || !generate.empty()) {
    std::fprintf(stderr, "bench_ik: --robot drchubo or jvrc1 (--generate: jvrc1 only)\n");
    return 2;
  }
  int rest_argc = static_cast<int>(rest.size());
  bench::run_registered(rest_argc, rest.data());

  const DrcHubo& r = robot();
  Rng rng(2016);
  // --- 1. fixed feet ---
  const FixedFeetProblem prob = targets_file.empty() ? generate_problem(r, 200, rng) : load_problem(r, targets_file);
  ik::WholeBodyIkData<kin::Model> d(r.model);
  ik::HierarchyFallbackData fallback;
  ik::StanceConstraints c = r.fixed_feet(prob.left, prob.right);
  // The defaults, then the paper's Alg. 1 to the letter (CoM always to the centre, loop until the
  // step vanishes), then DLS alone (no closed forms), for comparison.
  ik::WholeBodyIkParams paper;
  paper.balance_band = std::numeric_limits<double>::infinity();
  paper.stop_when_valid = false;
  paper.tolerance = 1e-6;
  paper.max_iterations = 200;
  ik::WholeBodyIkParams dls_only;
  dls_only.analytic = false;
  dls_only.max_iterations = 300;
  std::vector<double> times;
  int solved = 0;
  std::map<std::string, int> why;
  for (const auto& [prefix, params] : {std::pair{"ik_fixed_feet", ik::WholeBodyIkParams{}},
                                       std::pair{"ik_fixed_feet_paper", paper},
                                       std::pair{"ik_fixed_feet_dls_only", dls_only}}) {
    times.clear();
    solved = 0;
    why.clear();
    const bool pf_is_default = std::string(prefix) == "ik_fixed_feet";
    for (const Isometry3& T : prob.targets) {
      c.hand = ik::HandConstraint{r.r_palm, T};
      const auto t0 = std::chrono::steady_clock::now();
      // The defaults row is the pipeline's solve: Algorithm 1 with the prioritized hierarchy behind it.
      const auto q = pf_is_default ? ik::solve_grasp_ik_with_fallback(r.model, r.limbs, c, prob.stance, d, fallback, params)
                                   : ik::solve_whole_body_ik_for_grasp(r.model, r.limbs, c, prob.stance, d, params);
      times.push_back(us_since(t0));
      if (q) ++solved;
      else ++why[ik::to_string(d.stats.report.failure)];
    }
    const std::string pf = prefix;
    if (pf == "ik_fixed_feet") {
      bench::figure("ik_fixed_feet_targets", prob.source);
      bench::figure("ik_fixed_feet_count", static_cast<double>(prob.targets.size()));
    }
    bench::figure((pf + "_success").c_str(), static_cast<double>(solved) / static_cast<double>(prob.targets.size()));
    bench::figure((pf + "_median_us").c_str(), bench::median(times));
    bench::figure((pf + "_p90_us").c_str(), bench::quantile(times, 0.9));
    for (const auto& [k, v] : why) std::printf("%s_failures_%s=%d\n", pf.c_str(), k.c_str(), v);
  }

  // --- 2. Algorithm 2, free feet ---
  const auto ts = std::chrono::steady_clock::now();
  const ik::SeedStore seeds = ik_test::drchubo_seeds(r);
  bench::figure("ik_seed_generation_us", us_since(ts));
  bench::figure("ik_seed_count", static_cast<double>(seeds.size()));
  const Isometry3 planar_T_palm[2] = {
      planar_of(r.frame_at(r.stance, r.pelvis)).to_isometry().inverse() * r.frame_at(r.stance, r.r_palm),
      planar_of(r.frame_at(r.stance, r.pelvis)).to_isometry().inverse() * r.frame_at(r.stance, r.l_palm)};
  times.clear();
  solved = 0;
  why.clear();
  std::map<int, std::pair<int, int>> by_height;  // decimetre bin -> (solved, total)
  std::map<int, std::pair<int, int>> by_radius;
  for (int pass = 0; pass < 2; ++pass) {
  // pass 0: the palm held as in the seeds (turned by a random yaw); pass 1: also tilted by up to
  // 30 degrees about a random horizontal axis (orientations the seeds do not have).
  const std::string pf = pass == 0 ? "ik_grasp" : "ik_grasp_tilted";
  times.clear();
  solved = 0;
  why.clear();
  by_height.clear();
  by_radius.clear();
  for (int i = 0; i < n_grasps; ++i) {
    const int hand = i % 2;  // 0 right, 1 left
    const double h = uniform(rng, 0.6, 1.1), rad = 0.9 * std::sqrt(uniform01(rng));
    const double th = uniform(rng, -pi, pi), yaw = uniform(rng, -pi, pi);
    Isometry3 T = Isometry3::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix() * planar_T_palm[hand].linear();
    T.translation() = Vector3(rad * std::cos(th), rad * std::sin(th), h);
    if (pass == 1) {
      const double axis = uniform(rng, -pi, pi), tilt = uniform(rng, 0.0, pi / 6);
      T.linear() = Eigen::AngleAxisd(tilt, Vector3(std::cos(axis), std::sin(axis), 0)).toRotationMatrix() * T.linear();
    }
    ik::StanceConstraints g = r.free_feet();
    const Index frame = hand == 0 ? r.r_palm : r.l_palm;
    g.hand = ik::HandConstraint{frame, T};
    const auto t0 = std::chrono::steady_clock::now();
    const auto q = ik::find_grasping_configuration(r.model, r.limbs, g, r.pelvis, seeds,
                                                   hand == 0 ? "r_palm" : "l_palm", rng, d);
    times.push_back(us_since(t0));
    auto& hb = by_height[static_cast<int>(h * 10)];
    auto& rb = by_radius[static_cast<int>(rad * 10)];
    ++hb.second;
    ++rb.second;
    if (q) {
      ++solved;
      ++hb.first;
      ++rb.first;
    } else {
      ++why[ik::to_string(d.stats.report.failure)];
    }
  }
  bench::figure((pf + "_count").c_str(), n_grasps);
  bench::figure((pf + "_success").c_str(), static_cast<double>(solved) / n_grasps);
  bench::figure((pf + "_median_us").c_str(), bench::median(times));
  bench::figure((pf + "_p90_us").c_str(), bench::quantile(times, 0.9));
  for (const auto& [k, v] : why) std::printf("%s_failures_%s=%d\n", pf.c_str(), k.c_str(), v);
  for (const auto& [k, v] : by_height)
    std::printf("%s_success_height_%.1f=%g\n", pf.c_str(), k / 10.0, static_cast<double>(v.first) / v.second);
  for (const auto& [k, v] : by_radius)
    std::printf("%s_success_radius_%.1f=%g\n", pf.c_str(), k / 10.0, static_cast<double>(v.first) / v.second);
  }
  return 0;
}
