// The bundled DRC-HUBO: agrees with the reference URDF (joints, axes, limits, placements, masses,
// inertias), carries primitive collision geometry only, its named frames, chains and the
// walk-ready stance of the shared benchmark.
#include <catch2/catch.hpp>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "htamp/robots/drchubo/model.hpp"
#include "kinematics/fd_check.hpp"

using namespace htamp;

namespace {
std::string reference_urdf() { return std::string(HTAMP_REFERENCE_DIR) + "/drchubo/drchubo.urdf"; }

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool is_finger(const std::string& joint) { return joint.rfind("LF", 0) == 0 || joint.rfind("RF", 0) == 0; }

Isometry3 pose_from(const nlohmann::json& a) {
  return isometry_from_xyz_wxyz(a[0], a[1], a[2], a[3], a[4], a[5], a[6]);
}
}  // namespace

TEST_CASE("the bundled model loads with its sizes and mass", "[drchubo]") {
  const kin::Model m = drchubo::load_model();
  CHECK(m.has_floating_base());
  CHECK(m.nq() == 7 + 30);  // 51 reference joints minus 21 finger joints (fixed here)
  CHECK(m.nv() == 6 + 30);
  CHECK(m.nframes() == 52 + 4);
  CHECK(m.total_mass() == Approx(43.98).margin(0.005));
  CHECK(m.frame(m.frame_id(drchubo::pelvis_frame)).parent == 0);
  for (std::string_view f : {drchubo::left_sole_frame, drchubo::right_sole_frame, drchubo::left_palm_frame,
                             drchubo::right_palm_frame})
    CHECK(m.has_frame(f));
  const kin::Model fixed = drchubo::load_model(kin::RootJoint::Fixed);
  CHECK(fixed.nq() == 30);
}

TEST_CASE("the bundled URDF has a primitive per link and no meshes", "[drchubo][geometry]") {
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDFFile(drchubo::urdf_path());
  REQUIRE(u);
  CHECK(u->links_.size() == 52);
  for (const auto& [name, link] : u->links_) {
    INFO(name);
    REQUIRE(link->collision);
    CHECK(link->collision_array.size() >= 1);
    for (const auto& c : link->collision_array) {
      REQUIRE(c->geometry);
      CHECK(c->geometry->type != urdf::Geometry::MESH);
    }
    CHECK_FALSE(link->visual);
  }
  // The ankle-roll box reaches down to the sole plane (its bottom within 1 mm of it).
  const auto& foot = u->links_.at("Body_LAR")->collision;
  REQUIRE(foot->geometry->type == urdf::Geometry::BOX);
  const auto* box = static_cast<const urdf::Box*>(foot->geometry.get());
  const double bottom = foot->origin.position.z - 0.5 * box->dim.z;
  CHECK(bottom == Approx(-drchubo::sole_offset).margin(1e-3));
  CHECK(bottom <= -drchubo::sole_offset + 1e-3);
}

TEST_CASE("joints, axes, limits and placements equal the reference", "[drchubo][reference]") {
  const kin::Model m = drchubo::load_model();
  const kin::Model ref = kin::load_urdf(reference_urdf());
  for (kin::JointId j = 1; j < m.njoints(); ++j) {
    const kin::Joint& a = m.joint(j);
    INFO(a.name);
    REQUIRE(ref.has_joint(a.name));
    const kin::Joint& b = ref.joint(ref.joint_id(a.name));
    CHECK(a.type == b.type);
    CHECK(a.axis == b.axis);
    CHECK(a.lower == b.lower);
    CHECK(a.upper == b.upper);
    CHECK(a.velocity == b.velocity);
    CHECK((a.parent_T_joint.matrix() - b.parent_T_joint.matrix()).norm() < 1e-15);
    CHECK(m.joint(a.parent).name == ref.joint(b.parent).name);
  }
  int fingers = 0;
  for (const kin::Joint& b : ref.joints()) fingers += is_finger(b.name);
  CHECK(fingers == 21);
  CHECK(m.njoints() - 1 == ref.njoints() - 1 - fingers);
  // The knee as the README states it: axis y, thigh 0.3299.
  CHECK(m.joint(m.joint_id("LKP")).axis == Vector3::UnitY());
  CHECK(m.joint(m.joint_id("LKP")).parent_T_joint.translation().norm() == Approx(0.3299).margin(1e-4));
}

TEST_CASE("link masses and inertias read back as in the reference", "[drchubo][reference]") {
  const urdf::ModelInterfaceSharedPtr ours = urdf::parseURDFFile(drchubo::urdf_path());
  const urdf::ModelInterfaceSharedPtr ref = urdf::parseURDFFile(reference_urdf());
  REQUIRE(ours);
  REQUIRE(ref);
  double total = 0;
  for (const auto& [name, link] : ref->links_) {
    INFO(name);
    const auto it = ours->links_.find(name);
    REQUIRE(it != ours->links_.end());
    REQUIRE(link->inertial);
    REQUIRE(it->second->inertial);
    const urdf::Inertial& a = *it->second->inertial;
    const urdf::Inertial& b = *link->inertial;
    CHECK(a.mass == b.mass);
    CHECK(a.ixx == b.ixx);
    CHECK(a.ixy == b.ixy);
    CHECK(a.ixz == b.ixz);
    CHECK(a.iyy == b.iyy);
    CHECK(a.iyz == b.iyz);
    CHECK(a.izz == b.izz);
    CHECK(a.origin.position.x == b.origin.position.x);
    CHECK(a.origin.position.y == b.origin.position.y);
    CHECK(a.origin.position.z == b.origin.position.z);
    total += b.mass;
  }
  CHECK(total == Approx(43.98).margin(0.005));
  CHECK(drchubo::load_model().total_mass() == Approx(total).epsilon(1e-12));
}

TEST_CASE("every frame and the CoM match the reference at random configurations", "[drchubo][reference]") {
  const kin::Model m = drchubo::load_model();
  const kin::Model ref = kin::load_urdf(reference_urdf());
  kin::Data d(m), dr(ref);
  Rng rng(42);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorX q = kin::random_configuration(m, rng);
    VectorX qr = kin::neutral(ref);
    qr.head<7>() = q.head<7>();
    for (kin::JointId j = 1; j < m.njoints(); ++j) qr[ref.idx_q(m.joint(j).name)] = q[m.joint(j).idx_q];
    // Fingers stay at 0 in the reference: the bundled model fixes them there.
    kin::forward_kinematics(m, d, q);
    kin::forward_kinematics(ref, dr, qr);
    for (const kin::Frame& f : ref.frames()) {
      INFO(f.name);
      const Isometry3& a = kin::frame_placement(m, d, m.frame_id(f.name));
      const Isometry3& b = kin::frame_placement(ref, dr, ref.frame_id(f.name));
      CHECK((a.matrix() - b.matrix()).norm() < 1e-12);
    }
    CHECK((kin::center_of_mass(m, d) - kin::center_of_mass(ref, dr)).norm() < 1e-12);
  }
}

TEST_CASE("bundled DRC-HUBO Jacobians agree with finite differences", "[drchubo][jacobian]") {
  const kin::Model m = drchubo::load_model();
  Rng rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorX q = kin::random_configuration(m, rng);
    for (std::string_view f : {drchubo::left_sole_frame, drchubo::right_sole_frame, drchubo::left_palm_frame,
                               drchubo::right_palm_frame, std::string_view("Body_NK2")})
      CHECK(test::frame_jacobian_relative_error(m, q, m.frame_id(f)) <= 1e-6);
    CHECK(test::com_jacobian_relative_error(m, q) <= 1e-6);
  }
}

TEST_CASE("named chains run root to tip", "[drchubo][chains]") {
  const kin::Model m = drchubo::load_model();
  const auto check_chain = [&](auto names, std::string_view root_frame, std::string_view tip_frame) {
    kin::JointId parent = m.frame(m.frame_id(root_frame)).parent;
    for (std::string_view n : names) {
      INFO(n);
      const kin::JointId j = m.joint_id(n);
      CHECK(m.joint(j).parent == parent);
      parent = j;
    }
    CHECK(m.frame(m.frame_id(tip_frame)).parent == parent);
  };
  check_chain(drchubo::left_leg_joints, drchubo::pelvis_frame, drchubo::left_sole_frame);
  check_chain(drchubo::right_leg_joints, drchubo::pelvis_frame, drchubo::right_sole_frame);
  check_chain(drchubo::left_arm_joints, drchubo::torso_frame, drchubo::left_palm_frame);
  check_chain(drchubo::right_arm_joints, drchubo::torso_frame, drchubo::right_palm_frame);
  check_chain(drchubo::torso_joints, drchubo::pelvis_frame, drchubo::torso_frame);
  check_chain(drchubo::neck_joints, drchubo::torso_frame, "Body_NK2");
  CHECK(drchubo::right_sole_rectangle.y_min == -drchubo::left_sole_rectangle.y_max);
  CHECK(drchubo::right_sole_rectangle.y_max == -drchubo::left_sole_rectangle.y_min);
}

TEST_CASE("walk_ready reproduces the benchmark stance", "[drchubo][stance]") {
  const nlohmann::json bench =
      nlohmann::json::parse(read_text(std::string(HTAMP_REFERENCE_DIR) + "/bench/drchubo_ik_targets.json"));
  const kin::Model m = drchubo::load_model();
  const VectorX q = drchubo::walk_ready(m);
  REQUIRE(kin::within_limits(m, q));
  for (const auto& [name, value] : bench["stance_joints"].items()) {
    INFO(name);
    CHECK(q[m.idx_q(name)] == Approx(value.get<double>()).margin(1e-15));
  }
  kin::Data d(m);
  kin::forward_kinematics(m, d, q);
  const Isometry3 pelvis = pose_from(bench["pelvis"]);
  CHECK(pose_distance(kin::frame_placement(m, d, m.frame_id(drchubo::pelvis_frame)), pelvis).position < 1e-9);
  CHECK(q[2] == Approx(0.908938149943).margin(1e-9));
  for (const auto& [frame, key] : {std::pair{drchubo::left_sole_frame, "left_sole"},
                                   std::pair{drchubo::right_sole_frame, "right_sole"}}) {
    INFO(key);
    const Isometry3& T = kin::frame_placement(m, d, m.frame_id(frame));
    const PoseDistance e = pose_distance(T, pose_from(bench[key]));
    CHECK(e.position < 1e-9);
    CHECK(e.angle < 1e-9);
    CHECK(std::abs(T.translation().z()) < 1e-12);  // flat on the floor
  }
  // The CoM of the stance lies over the support polygon's x-span of the soles.
  const Vector3 c = kin::center_of_mass(m, d);
  CHECK(c.x() > drchubo::sole_x_min);
  CHECK(c.x() < drchubo::sole_x_max);
  CHECK(std::abs(c.y()) < 0.0885);
}

TEST_CASE("HTAMP_DATA_DIR overrides the data directory", "[drchubo][data]") {
  const std::string compiled = drchubo::data_dir();
  ::setenv("HTAMP_DATA_DIR", "/nonexistent-htamp-data", 1);
  CHECK(drchubo::urdf_path() == "/nonexistent-htamp-data/robots/drchubo/drchubo.urdf");
  CHECK_THROWS_AS(drchubo::load_model(), kin::UrdfError);
  ::unsetenv("HTAMP_DATA_DIR");
  CHECK(drchubo::data_dir() == compiled);
}

TEST_CASE("a URDF variant loads when it has the DRC-HUBO's joints and links, else names what is missing",
          "[drchubo][data]") {
  const std::string bad = std::string(HTAMP_TEST_DATA_DIR) + "/bad/urdf/";
  const kin::Model bundled = drchubo::load_model_from(drchubo::urdf_path());
  CHECK(bundled.nq() == drchubo::load_model().nq());
  try {
    (void)drchubo::load_model_from(bad + "drchubo_missing_joint.urdf");
    FAIL("a DRC-HUBO without its joint LSP loaded");
  } catch (const kin::UrdfError& e) {
    const std::string msg = e.what();
    CHECK(msg.find("drchubo_missing_joint.urdf") != std::string::npos);
    CHECK(msg.find("joint 'LSP': missing") != std::string::npos);
  }
  // A valid URDF of another robot is not a DRC-HUBO: the first missing joint is named.
  const std::string other = std::string(HTAMP_TEST_DATA_DIR) + "/../kinematics/data/moving_link_without_inertial.urdf";
  CHECK_NOTHROW(kin::load_urdf(other));
  CHECK_THROWS_WITH(drchubo::load_model_from(other), Catch::Contains("moving_link_without_inertial.urdf: joint 'LHY'"));
}
