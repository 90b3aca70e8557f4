// URDF loading: each malformed file gets a UrdfError naming the file and the problem; a good file
// reads back as written; the reference DRC-HUBO loads with its facts.
#include <catch2/catch.hpp>

#include <string>

#include "htamp/kinematics/kinematics.hpp"
#include "htamp/kinematics/urdf.hpp"
#include "kinematics/fd_check.hpp"

using namespace htamp;
using Catch::Matchers::Contains;

namespace {
std::string bad(const std::string& name) { return std::string(HTAMP_TEST_DATA_DIR) + "/bad/urdf/" + name; }
std::string reference_urdf() { return std::string(HTAMP_REFERENCE_DIR) + "/drchubo/drchubo.urdf"; }

/// The message of the UrdfError that loading `path` throws ("" when it loads).
std::string error_of(const std::string& path) {
  try {
    kin::load_urdf(path);
  } catch (const kin::UrdfError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("UrdfError is an htamp::Error", "[urdf]") {
  CHECK_THROWS_AS(kin::load_urdf(bad("planar_joint.urdf")), htamp::Error);
}

TEST_CASE("each malformed URDF gets its own error", "[urdf][bad]") {
  struct Case {
    const char* file;
    const char* says;
  };
  const Case cases[] = {
      {"does_not_exist.urdf", "cannot open"},
      {"not_xml.urdf", "not a valid URDF"},
      {"bad_xml.urdf", "Error reading end tag"},
      {"planar_joint.urdf", "joint 'j' has type planar"},
      {"floating_joint.urdf", "joint 'j' has type floating"},
      {"zero_axis.urdf", "joint 'j' has a zero axis"},
      {"loop_two_parents.urdf", "link 'c' is the child of two joints"},
      {"loop_cycle.urdf", "not connected to the root"},
      {"revolute_without_limit.urdf", "does not specify limits"},
      {"missing_child_link.urdf", "child link [ghost] of joint [j] not found"},
      {"inverted_limits.urdf", "joint 'j' has lower limit > upper limit"},
  };
  for (const Case& c : cases) {
    INFO(c.file);
    const std::string msg = error_of(bad(c.file));
    CHECK_THAT(msg, Contains(c.file));
    CHECK_THAT(msg, Contains(c.says));
  }
}

TEST_CASE("a moving link without inertial loads; fixed joints merge; continuous joints", "[urdf]") {
  const std::string path = std::string(HTAMP_TEST_DATA_DIR) + "/../kinematics/data/moving_link_without_inertial.urdf";
  const kin::Model m = kin::load_urdf(path, kin::RootJoint::Fixed);
  CHECK(m.nq() == 2);
  CHECK(m.nframes() == 4);
  CHECK(m.total_mass() == Approx(2.0));  // a and d; b, c massless
  const kin::Joint& j = m.joint(m.joint_id("j"));
  CHECK(j.type == kin::JointType::Revolute);
  CHECK(j.parent_T_joint.translation().z() == Approx(0.1));
  const kin::Joint& k = m.joint(m.joint_id("k"));
  CHECK(k.lower == Approx(-std::numbers::pi));
  CHECK(k.axis == Vector3::UnitY());
  CHECK_FALSE(m.has_joint("f"));  // fixed: merged
  const kin::Frame& c = m.frame(m.frame_id("c"));
  CHECK(c.parent == m.joint_id("j"));
  CHECK(c.joint_T_frame.translation().z() == Approx(0.2));
}

TEST_CASE("the reference DRC-HUBO URDF loads with its facts", "[urdf][drchubo]") {
  const kin::Model m = kin::load_urdf(reference_urdf());
  CHECK(m.nq() == 7 + 51);
  CHECK(m.nv() == 6 + 51);
  CHECK(m.nframes() == 52);
  CHECK(m.total_mass() == Approx(43.98).margin(0.005));
  CHECK(m.frame(m.frame_id("Body_TSY")).parent == 0);
  const kin::Joint& lkp = m.joint(m.joint_id("LKP"));
  CHECK(lkp.axis == Vector3::UnitY());
  CHECK(m.joint(m.joint_id("LF32")).axis == Vector3::UnitX());  // no <axis>: URDF's default
  // Standing straight, the sole is 0.961 m below the pelvis origin.
  kin::Data d(m);
  kin::forward_kinematics(m, d, kin::neutral(m));
  const double ankle_z = kin::frame_placement(m, d, m.frame_id("Body_LAR")).translation().z();
  CHECK(ankle_z - 0.13713 == Approx(-0.961).margin(5e-4));
}

TEST_CASE("reference DRC-HUBO Jacobians agree with finite differences", "[urdf][drchubo][jacobian]") {
  const kin::Model m = kin::load_urdf(reference_urdf());
  Rng rng(2016);
  for (int trial = 0; trial < 10; ++trial) {
    const VectorX q = kin::random_configuration(m, rng);
    for (const char* f : {"Body_LAR", "Body_RWR", "Body_LF33", "Body_NK2", "Body_TSY"})
      CHECK(test::frame_jacobian_relative_error(m, q, m.frame_id(f)) <= 1e-6);
    CHECK(test::com_jacobian_relative_error(m, q) <= 1e-6);
  }
}
