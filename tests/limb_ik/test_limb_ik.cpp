// Closed-form DRC-HUBO limb IK: FK -> IK -> FK round trips on the reference URDF, the README's
// geometric facts, unreachable and singular targets.

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <urdf_parser/urdf_parser.h>

#include "htamp/core/pose.hpp"
#include "htamp/core/random.hpp"
#include "htamp/robots/drchubo/arm_ik.hpp"
#include "htamp/robots/drchubo/leg_ik.hpp"
#include "htamp/robots/drchubo/limb_chain.hpp"

using namespace htamp;
using namespace htamp::drchubo;

namespace {

const urdf::ModelInterface& reference_urdf() {
  static const urdf::ModelInterfaceSharedPtr model =
      urdf::parseURDFFile(std::string(HTAMP_REFERENCE_DIR) + "/drchubo/drchubo.urdf");
  if (!model) throw htamp::Error("cannot parse the reference URDF");
  return *model;
}

template <int N>
Eigen::Matrix<double, N, 1> random_in_limits(const LimbChain& chain, Rng& rng) {
  Eigen::Matrix<double, N, 1> q;
  for (int i = 0; i < N; ++i) {
    const LimbJoint& j = chain.joints[static_cast<std::size_t>(i)];
    q[i] = uniform(rng, j.lower, j.upper);
  }
  return q;
}

struct RoundTripStats {
  int targets = 0, solutions = 0, original_found = 0;
  double max_position_error = 0, max_angle_error = 0, max_original_distance = 0;
};

// Checks every solution against the chain's own FK (independent of the solver's) and limits.
template <class Solutions>
void check_solutions(const LimbChain& chain, const Isometry3& target, const Solutions& sols,
                     RoundTripStats& st) {
  for (const auto& q : sols) {
    REQUIRE(q.allFinite());
    REQUIRE(within_limits(chain, q));
    const PoseDistance d = pose_distance(limb_forward(chain, q), target);
    st.max_position_error = std::max(st.max_position_error, d.position);
    st.max_angle_error = std::max(st.max_angle_error, d.angle);
    REQUIRE(d.position <= 1e-9);
    REQUIRE(d.angle <= 1e-9);
  }
}

template <class Solutions, class Config>
double distance_to_nearest(const Solutions& sols, const Config& q) {
  double best = 1e300;
  for (const auto& s : sols) best = std::min(best, (s - q).cwiseAbs().maxCoeff());
  return best;
}

void print(const char* what, const RoundTripStats& st) {
  WARN(what << ": " << st.targets << " targets, " << st.solutions << " solutions, original found "
            << st.original_found << ", max position error " << st.max_position_error
            << " m, max angle error " << st.max_angle_error << " rad, max distance to original "
            << st.max_original_distance);
}

constexpr int round_trips = 10000;

}  // namespace

TEST_CASE("limb chains read from the URDF match the README's facts", "[limb_ik]") {
  for (const Side s : {Side::left, Side::right}) {
    const double y = s == Side::left ? 1.0 : -1.0;
    const LimbChain leg = leg_chain_from_urdf(reference_urdf(), s);
    REQUIRE(leg.size() == 6);
    CHECK(leg.base_frame == "Body_TSY");
    const LegIk ik(leg);
    CHECK((ik.hip_centre() - Vector3(0, y * 0.0885, -0.164)).norm() < 1e-12);
    // Thigh 0.3299 and shank 0.3300 straight down; the sole 0.13713 below the ankle centre.
    CHECK((ik.ankle_centre() - Vector3(0, y * 0.0885, -0.164 - 0.3299 - 0.33)).norm() < 1e-12);
    const Isometry3 sole0 = limb_forward(leg, Eigen::Matrix<double, 6, 1>::Zero());
    CHECK(sole0.translation().z() == Approx(-0.96103).margin(1e-12));
    CHECK(sole0.linear().isIdentity(1e-12));

    const LimbChain arm = arm_chain_from_urdf(reference_urdf(), s);
    REQUIRE(arm.size() == 7);
    CHECK(arm.base_frame == "Body_Torso");
    const ArmIk aik(arm);
    CHECK((aik.shoulder_centre() - Vector3(0.001, y * 0.2295, 0.2061)).norm() < 1e-12);
    // Upper arm 0.300 down with the elbow 0.030 forward, forearm 0.3138 with the 0.030 back.
    const Vector3 elbow = arm.joints[0].parent_T_joint.translation() +
                          arm.joints[1].parent_T_joint.translation() +
                          arm.joints[2].parent_T_joint.translation() +
                          arm.joints[3].parent_T_joint.translation();
    CHECK((elbow - aik.shoulder_centre() - Vector3(0.03, 0, -0.3)).norm() < 1e-12);
    CHECK((aik.wrist_centre() - elbow - Vector3(-0.03, 0, -0.3138)).norm() < 1e-12);
  }
}

TEST_CASE("the solvers' forward kinematics agree with the chain's", "[limb_ik]") {
  Rng rng(7);
  for (const Side s : {Side::left, Side::right}) {
    const LimbChain leg = leg_chain_from_urdf(reference_urdf(), s);
    const LimbChain arm = arm_chain_from_urdf(reference_urdf(), s);
    const LegIk lik(leg);
    const ArmIk aik(arm);
    for (int i = 0; i < 100; ++i) {
      const auto ql = random_in_limits<6>(leg, rng);
      const auto qa = random_in_limits<7>(arm, rng);
      const PoseDistance dl = pose_distance(lik.forward(ql), limb_forward(leg, ql));
      const PoseDistance da = pose_distance(aik.forward(qa), limb_forward(arm, qa));
      CHECK(dl.position < 1e-13);
      CHECK(dl.angle < 1e-12);
      CHECK(da.position < 1e-13);
      CHECK(da.angle < 1e-12);
    }
  }
}

TEST_CASE("leg IK round trips: exact, in limits, original among the solutions", "[limb_ik]") {
  for (const Side s : {Side::left, Side::right}) {
    const LimbChain leg = leg_chain_from_urdf(reference_urdf(), s);
    const LegIk ik(leg);
    Rng rng(s == Side::left ? 11 : 12);
    RoundTripStats st;
    LegIk::Solutions sols;
    for (int i = 0; i < round_trips; ++i) {
      const auto q = random_in_limits<6>(leg, rng);
      const Isometry3 target = limb_forward(leg, q);
      const int n = ik.solve(target, sols);
      REQUIRE(n == sols.count);
      REQUIRE(n <= 8);
      ++st.targets;
      st.solutions += n;
      check_solutions(leg, target, sols, st);
      const double d = distance_to_nearest(sols, q);
      st.max_original_distance = std::max(st.max_original_distance, d);
      REQUIRE(d <= 1e-7);
      ++st.original_found;
    }
    print(s == Side::left ? "left leg" : "right leg", st);
  }
}

TEST_CASE("arm IK round trips at the original shoulder yaw", "[limb_ik]") {
  for (const Side s : {Side::left, Side::right}) {
    const LimbChain arm = arm_chain_from_urdf(reference_urdf(), s);
    const ArmIk ik(arm);
    Rng rng(s == Side::left ? 21 : 22);
    RoundTripStats st;
    ArmIk::Solutions sols;
    for (int i = 0; i < round_trips; ++i) {
      const auto q = random_in_limits<7>(arm, rng);
      const Isometry3 target = limb_forward(arm, q);
      const int n = ik.solve(target, ik.parameter_of(q), sols);
      REQUIRE(n == sols.count);
      ++st.targets;
      st.solutions += n;
      check_solutions(arm, target, sols, st);
      for (const auto& qs : sols) REQUIRE(qs[ArmIk::parameter_joint] == Approx(q[2]).margin(1e-10));
      const double d = distance_to_nearest(sols, q);
      st.max_original_distance = std::max(st.max_original_distance, d);
      REQUIRE(d <= 1e-7);
      ++st.original_found;
    }
    print(s == Side::left ? "left arm" : "right arm", st);
  }
}

TEST_CASE("unreachable targets have no solution", "[limb_ik]") {
  Rng rng(31);
  for (const Side s : {Side::left, Side::right}) {
    const LimbChain leg = leg_chain_from_urdf(reference_urdf(), s);
    const LimbChain arm = arm_chain_from_urdf(reference_urdf(), s);
    const LegIk lik(leg);
    const ArmIk aik(arm);
    LegIk::Solutions ls;
    ArmIk::Solutions as;
    for (int i = 0; i < 200; ++i) {
      Isometry3 tl = limb_forward(leg, random_in_limits<6>(leg, rng));
      Isometry3 ta = limb_forward(arm, random_in_limits<7>(arm, rng));
      const Vector3 dir = Vector3(normal(rng), normal(rng), normal(rng)).normalized();
      tl.translation() += 2.0 * dir;
      ta.translation() += 2.0 * dir;
      CHECK(lik.solve(tl, ls) == 0);
      CHECK(ls.empty());
      for (const double p : {-1.0, 0.0, 1.0}) CHECK(aik.solve(ta, p, as) == 0);
      LegIk::Configuration ql;
      ArmIk::Configuration qa;
      CHECK_FALSE(lik.solve_nearest(tl, LegIk::Configuration::Zero(), ql));
      CHECK_FALSE(aik.solve_nearest(ta, ArmIk::Configuration::Zero(), qa));
    }
    // A shoulder yaw outside its limits is no parameter value (not even modulo 2 pi).
    const Isometry3 t0 = limb_forward(arm, ArmIk::Configuration::Zero());
    CHECK(aik.solve(t0, 0.0, as) >= 1);
    CHECK(aik.solve(t0, 4.0, as) == 0);
    CHECK(aik.solve(t0, -4.0, as) == 0);
    CHECK(aik.solve(t0, 2.0 * pi, as) == 0);
  }
}

TEST_CASE("singular configurations give finite, exact solutions", "[limb_ik]") {
  for (const Side s : {Side::left, Side::right}) {
    const LimbChain leg = leg_chain_from_urdf(reference_urdf(), s);
    const LimbChain arm = arm_chain_from_urdf(reference_urdf(), s);
    const LegIk lik(leg);
    const ArmIk aik(arm);
    RoundTripStats st;

    // Straight leg (knee at its boundary of reach), with and without hip and ankle turns.
    LegIk::Configuration ql = LegIk::Configuration::Zero();
    LegIk::Solutions ls;
    for (const double yaw : {0.0, 0.3}) {
      ql[0] = yaw;
      ql[4] = yaw;
      const Isometry3 t = limb_forward(leg, ql);
      REQUIRE(lik.solve(t, ls) >= 1);
      check_solutions(leg, t, ls, st);
      CHECK(distance_to_nearest(ls, ql) <= 1e-6);
    }

    // Wrist pitch 0: wrist yaw and roll axes line up (a one-parameter family of solutions).
    ArmIk::Configuration qa;
    qa << 0.3, 0.4, 0.2, -1.0, 0.5, 0.0, -0.4;
    if (s == Side::right) qa[1] = -0.4;
    ArmIk::Solutions as;
    for (const ArmIk::Configuration& q : {qa, ArmIk::Configuration::Zero().eval()}) {
      const Isometry3 t = limb_forward(arm, q);
      REQUIRE(aik.solve(t, q[2], as) >= 1);
      check_solutions(arm, t, as, st);
    }
    // Hand on the shoulder-wrist line of maximal reach: the elbow at its stretch singularity.
    const Isometry3 far = limb_forward(arm, ArmIk::Configuration::Zero());
    aik.solve(far, 0.0, as);
    check_solutions(arm, far, as, st);
  }
}

TEST_CASE("solve_nearest returns the seed when the seed is a solution", "[limb_ik]") {
  Rng rng(41);
  for (const Side s : {Side::left, Side::right}) {
    const LimbChain leg = leg_chain_from_urdf(reference_urdf(), s);
    const LimbChain arm = arm_chain_from_urdf(reference_urdf(), s);
    const LegIk lik(leg);
    const ArmIk aik(arm);
    for (int i = 0; i < 200; ++i) {
      const auto ql = random_in_limits<6>(leg, rng);
      const auto qa = random_in_limits<7>(arm, rng);
      LegIk::Configuration ol = LegIk::Configuration::Zero();
      ArmIk::Configuration oa = ArmIk::Configuration::Zero();
      REQUIRE(lik.solve_nearest(limb_forward(leg, ql), ql, ol));
      CHECK((ol - ql).cwiseAbs().maxCoeff() < 1e-7);
      REQUIRE(aik.solve_nearest(limb_forward(arm, qa), qa, oa));
      CHECK((oa - qa).cwiseAbs().maxCoeff() < 1e-7);
    }
    // A seed a little off the target's configuration: the answer is exact and near the seed.
    for (int i = 0; i < 200; ++i) {
      const auto qa = random_in_limits<7>(arm, rng);
      const Isometry3 t = limb_forward(arm, qa);
      ArmIk::Configuration seed = qa;
      seed[2] += aik.search().step;  // the search samples qa[2] = seed[2] - step
      ArmIk::Configuration oa = ArmIk::Configuration::Zero();
      if (!aik.solve_nearest(t, seed, oa)) continue;
      const PoseDistance d = pose_distance(limb_forward(arm, oa), t);
      CHECK(d.position <= 1e-9);
      CHECK(d.angle <= 1e-9);
      CHECK(within_limits(arm, oa));
      CHECK((oa - seed).norm() <= (qa - seed).norm() + 1e-9);
    }
  }
}

TEST_CASE("bad limb chains are refused with an error", "[limb_ik]") {
  const LimbChain leg = leg_chain_from_urdf(reference_urdf(), Side::left);
  const LimbChain arm = arm_chain_from_urdf(reference_urdf(), Side::left);
  CHECK_THROWS_AS(LegIk(arm), htamp::Error);
  CHECK_THROWS_AS(ArmIk(leg), htamp::Error);
  LimbChain bent = leg;
  bent.joints[2].parent_T_joint.translation().x() += 0.01;  // hip pitch off the yaw/roll point
  CHECK_THROWS_AS(LegIk(bent), htamp::Error);
  LimbChain bent_arm = arm;
  bent_arm.joints[5].parent_T_joint.translation().y() += 0.01;  // wrist pitch off the wrist axis
  CHECK_THROWS_AS(ArmIk(bent_arm), htamp::Error);

  const std::array<std::string_view, 2> wrong_order{"LHR", "LHY"};
  CHECK_THROWS_AS(ik::limb_chain_from_urdf(reference_urdf(), "Body_TSY", wrong_order, "x",
                                       Isometry3::Identity()),
                  htamp::Error);
  const std::array<std::string_view, 1> missing{"NOPE"};
  CHECK_THROWS_AS(ik::limb_chain_from_urdf(reference_urdf(), "Body_TSY", missing, "x",
                                       Isometry3::Identity()),
                  htamp::Error);
}

TEST_CASE("leg IK handles offsets the DRC-HUBO does not have", "[limb_ik]") {
  // The derivation assumes only the intersecting hip and ankle axes: give the knee a forward and
  // a lateral offset and tilt the first joint, and the round trips stay exact.
  LimbChain leg = leg_chain_from_urdf(reference_urdf(), Side::left);
  leg.joints[3].parent_T_joint.translation() += Vector3(0.02, 0.015, 0.0);
  leg.joints[4].parent_T_joint.translation() += Vector3(-0.01, 0.0, 0.005);
  leg.joints[0].parent_T_joint.linear() = Eigen::AngleAxisd(0.2, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  leg.last_T_tip.linear() = Eigen::AngleAxisd(0.1, Vector3::UnitY()).toRotationMatrix();
  const LegIk ik(leg);
  Rng rng(51);
  RoundTripStats st;
  LegIk::Solutions sols;
  for (int i = 0; i < 2000; ++i) {
    const auto q = random_in_limits<6>(leg, rng);
    const Isometry3 t = limb_forward(leg, q);
    ik.solve(t, sols);
    check_solutions(leg, t, sols, st);
    REQUIRE(distance_to_nearest(sols, q) <= 1e-7);
  }
}
