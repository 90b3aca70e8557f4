// Link geometry from the bundled DRC-HUBO URDF on the kin::Model frames.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/backends/primitive/backend.hpp"
#include "htamp/collision/robot_geometry.hpp"
#include "htamp/collision/urdf.hpp"
#include "htamp/core/random.hpp"
#include "htamp/kinematics/algorithms.hpp"
#include "htamp/kinematics/urdf.hpp"

using namespace htamp;
using namespace htamp::collision;

namespace {
std::string drchubo_urdf() { return std::string(HTAMP_DATA_DIR) + "/robots/drchubo/drchubo.urdf"; }
}  // namespace

TEST_CASE("DRC-HUBO link geometry from the URDF", "[collision][robot]") {
  const kin::Model model = kin::load_urdf(drchubo_urdf());
  std::vector<std::string> skipped;
  RobotGeometry g = load_robot_geometry(drchubo_urdf(), model, &skipped);
  CHECK(g.links.size() == 52);  // the 52 <box> collision elements
  CHECK(skipped.empty());
  for (const LinkGeometry& l : g.links) {
    CHECK(l.frame == model.frame_id(l.name.substr(0, l.name.find('#'))));
    CHECK(std::holds_alternative<Box>(l.shape));
  }
  // Adjacent links may touch: the left shoulder pitch link and the torso.
  CHECK(g.allowed.allowed(model.frame_id("Body_Torso"), model.frame_id("Body_LSP")));
  CHECK_FALSE(g.allowed.allowed(model.frame_id("Body_Torso"), model.frame_id("Body_LWR")));

  kin::Data data(model);
  const VectorX q = kin::neutral(model);
  kin::forward_kinematics(model, data, q);

  backends::PrimitiveBackend p;
  backends::FclBackend f;
  p.set_robot_geometry(g);
  f.set_robot_geometry(g);
  CHECK(p.robot_hits_self(data.world_T_frame) == f.robot_hits_self(data.world_T_frame));
  // After allowing what touches at neutral, neutral is free of self-collision.
  const std::size_t added = allow_pairs_colliding_at(g, data.world_T_frame);
  INFO("pairs touching at neutral: " << added);
  p.set_robot_geometry(g);
  f.set_robot_geometry(g);
  CHECK_FALSE(p.robot_hits_self(data.world_T_frame));
  CHECK_FALSE(f.robot_hits_self(data.world_T_frame));

  // A slab through the torso frame is hit; moved 5 m up it is not.
  const Vector3 torso = data.world_T_frame[static_cast<std::size_t>(model.frame_id("Body_Torso"))]
                            .translation();
  Isometry3 slab_pose = Isometry3::Identity();
  slab_pose.translation() = torso;
  const ObjectId slab = p.add_object("slab", Box{Vector3(4, 4, 0.05)}, slab_pose);
  CHECK(p.robot_hits_world(data.world_T_frame));
  slab_pose.translation().z() += 5;
  p.set_object_pose(slab, slab_pose);
  CHECK_FALSE(p.robot_hits_world(data.world_T_frame));
}

TEST_CASE("robot_geometry_from_urdf: spheres, cylinders, meshes skipped", "[collision][robot]") {
  const std::string xml = R"(<robot name="r">
    <link name="a"><collision><origin xyz="0 0 0.5" rpy="0 0 0"/><geometry><cylinder radius="0.1" length="1"/></geometry></collision></link>
    <link name="b"><collision><geometry><sphere radius="0.2"/></geometry></collision>
                   <collision><geometry><mesh filename="x.stl"/></geometry></collision></link>
    <link name="c"/>
    <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
    <joint name="k" type="fixed"><parent link="b"/><child link="c"/></joint>
  </robot>)";
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(xml);
  REQUIRE(u);
  std::vector<std::string> skipped;
  const RobotGeometry g = robot_geometry_from_urdf(
      *u, [](const std::string& n) { return n == "a" ? 0 : n == "b" ? 1 : 2; }, &skipped);
  REQUIRE(g.links.size() == 2);
  CHECK(skipped == std::vector<std::string>{"b"});
  for (const LinkGeometry& l : g.links) {
    if (l.name == "a") {
      CHECK(std::get<Cylinder>(l.shape).length == 1.0);
      CHECK(l.frame_T_shape.translation().z() == 0.5);
    } else {
      CHECK(l.frame == 1);
      CHECK(std::get<Sphere>(l.shape).radius == 0.2);
    }
  }
  CHECK(g.allowed.allowed(0, 1));
  CHECK(g.allowed.allowed(1, 2));
  CHECK_FALSE(g.allowed.allowed(0, 2));
}

// The engine tests the self pairs of a placed robot a link at a time against all later links,
// into a bit mask (collision/engine.hpp); here every pair is tested on its own, as the definition
// reads, over random configurations within the joint limits about neutral (many in self-collision,
// many not).
TEST_CASE("robot_hits_self agrees with a test of every self pair on its own", "[collision][robot]") {
  const kin::Model model = kin::load_urdf(drchubo_urdf());
  RobotGeometry g = load_robot_geometry(drchubo_urdf(), model);
  kin::Data data(model);
  kin::forward_kinematics(model, data, kin::neutral(model));
  allow_pairs_colliding_at(g, data.world_T_frame);
  backends::FclBackend f;
  backends::PrimitiveBackend p;
  f.set_robot_geometry(g);
  p.set_robot_geometry(g);
  Rng rng(7);
  int hits = 0;
  const int trials = 400;
  for (int t = 0; t < trials; ++t) {
    VectorX q = kin::neutral(model);
    for (Index k = 7; k < model.nq(); ++k) {
      // About neutral, so that about half the configurations are free of self-collision.
      const double lo = std::max(model.lower_limits()[k], q[k] - 0.1), hi = std::min(model.upper_limits()[k], q[k] + 0.1);
      q[k] = uniform(rng, lo, hi);
    }
    kin::forward_kinematics(model, data, q);
    const auto every_pair = [&](const auto& backend) {
      for (std::size_t i = 0; i < g.links.size(); ++i)
        for (std::size_t j = i + 1; j < g.links.size(); ++j) {
          if (g.allowed.allowed(g.links[i].frame, g.links[j].frame)) continue;
          const auto placed = [&](const LinkGeometry& l) {
            return place(l.shape, data.world_T_frame[static_cast<std::size_t>(l.frame)] * l.frame_T_shape);
          };
          const PlacedShape a = placed(g.links[i]), b = placed(g.links[j]);
          if (overlaps(a.aabb, b.aabb) && backend.narrowphase().intersect(a, b)) return true;
        }
      return false;
    };
    const bool expected = every_pair(f);
    hits += expected ? 1 : 0;
    INFO("trial " << t);
    CHECK(f.robot_hits_self(data.world_T_frame) == expected);
    CHECK(p.robot_hits_self(data.world_T_frame) == every_pair(p));
    CHECK(collision::robot_in_collision(f, std::span<const Isometry3>(data.world_T_frame)) == expected);  // no world
  }
  INFO("configurations in self-collision: " << hits << " of " << trials);
  CHECK(hits > trials / 10);
  CHECK(hits < trials - trials / 10);
}
