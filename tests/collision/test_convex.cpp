// Convex hulls: the hull reader, htamp's GJK against the exact box test, and both backends on
// hulls (FclBackend through FCL's libccd GJK on fcl::Convex, PrimitiveBackend through htamp's GJK).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/backends/primitive/backend.hpp"
#include "htamp/collision/convex.hpp"
#include "htamp/collision/exact.hpp"
#include "htamp/collision/gjk.hpp"
#include "htamp/collision/qhull_file.hpp"
#include "htamp/core/random.hpp"

using namespace htamp;
using namespace htamp::collision;

namespace {

/// The box of half extents h as a hull of its 8 corners and 12 triangles.
Convex box_hull(const Vector3& h) {
  std::vector<Vector3> p;
  for (int i = 0; i < 8; ++i) p.emplace_back((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
  const std::vector<std::array<int, 3>> f{{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                                          {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return make_convex_hull(p, f, "box hull");
}

Isometry3 random_pose(Rng& rng, double spread) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = Quaternion(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)).normalized().toRotationMatrix();
  T.translation() = Vector3(uniform(rng, -spread, spread), uniform(rng, -spread, spread), uniform(rng, -spread, spread));
  return T;
}

std::string hull_file() { return std::string(HTAMP_DATA_DIR) + "/robots/jvrc1/convex/R_KNEE_S-ch.txt"; }

}  // namespace

TEST_CASE("read_qhull_hull keeps the hull's vertices and faces", "[collision][convex]") {
  const Convex c = read_qhull_hull(hull_file());
  REQUIRE(c.hull);
  // Euler's formula for a convex polyhedron of triangles: V - E + F = 2 with E = 3F/2.
  const auto V = static_cast<long>(c.hull->vertices.size()), F = static_cast<long>(c.hull->faces.size());
  CHECK(V - 3 * F / 2 + F == 2);
  CHECK(c.hull->radius > 0.05);
  CHECK(c.hull->radius < 0.5);
  // Every face's outward normal has every vertex behind (or on) its plane.
  for (const auto& f : c.hull->faces) {
    const Vector3 &a = c.hull->vertices[static_cast<std::size_t>(f[0])], &b = c.hull->vertices[static_cast<std::size_t>(f[1])],
                  &d = c.hull->vertices[static_cast<std::size_t>(f[2])];
    const Vector3 n = (b - a).cross(d - a);
    for (const Vector3& v : c.hull->vertices) REQUIRE(n.dot(v - a) <= 1e-9 * n.norm());
  }
}

TEST_CASE("read_qhull_hull names the file and the line of a bad hull", "[collision][convex]") {
  const std::string path = "test_convex_bad_hull.txt";
  {
    std::ofstream out(path);
    out << "3\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 9\n3 0 2 3\n3 1 2 3\n";
  }
  CHECK_THROWS_WITH(read_qhull_hull(path), Catch::Contains(path) && Catch::Contains("face index 9 out of range"));
  {
    std::ofstream out(path);
    out << "3\n4 4 6\n0 0 0\n1 0 0\n";
  }
  CHECK_THROWS_WITH(read_qhull_hull(path), Catch::Contains(path) && Catch::Contains("ends early"));
  std::remove(path.c_str());
  CHECK_THROWS_WITH(read_qhull_hull("no/such/hull.txt"), Catch::Contains("no/such/hull.txt") && Catch::Contains("cannot open"));
}

TEST_CASE("GJK on box hulls agrees with the separating-axis box test", "[collision][convex]") {
  Rng rng(7);
  int hits = 0, misses = 0;
  for (int k = 0; k < 4000; ++k) {
    const Vector3 ha(uniform(rng, 0.02, 0.3), uniform(rng, 0.02, 0.3), uniform(rng, 0.02, 0.3));
    const Vector3 hb(uniform(rng, 0.02, 0.3), uniform(rng, 0.02, 0.3), uniform(rng, 0.02, 0.3));
    const Isometry3 Ta = random_pose(rng, 0.4), Tb = random_pose(rng, 0.4);
    const PlacedShape boxa = place(Box::from_half_extents(ha), Ta), boxb = place(Box::from_half_extents(hb), Tb);
    const Convex ca = box_hull(ha), cb = box_hull(hb);  // placed shapes point at their hulls
    const PlacedShape hulla = place(ca, Ta), hullb = place(cb, Tb);
    const bool want = exact::box_box(ha, Ta.linear(), Ta.translation(), hb, Tb.linear(), Tb.translation());
    REQUIRE(gjk::intersect(hulla, hullb) == want);
    REQUIRE(gjk::intersect(boxa, hullb) == want);  // a box through its support function
    REQUIRE(exact::intersect(hulla, boxb) == want);  // collision::exact hands hulls to GJK
    (want ? hits : misses)++;
  }
  CHECK(hits > 500);
  CHECK(misses > 500);
}

TEST_CASE("GJK on spheres and capsules against hulls agrees with the exact tests", "[collision][convex]") {
  Rng rng(11);
  for (int k = 0; k < 3000; ++k) {
    const Vector3 h(uniform(rng, 0.05, 0.3), uniform(rng, 0.05, 0.3), uniform(rng, 0.05, 0.3));
    const Isometry3 Ta = random_pose(rng, 0.4), Tb = random_pose(rng, 0.4);
    const Shape other = k % 2 ? Shape(Sphere{uniform(rng, 0.02, 0.2)}) : Shape(Capsule{uniform(rng, 0.02, 0.15), uniform(rng, 0.0, 0.4)});
    const Convex c = box_hull(h);
    const PlacedShape box = place(Box::from_half_extents(h), Ta), hull = place(c, Ta), o = place(other, Tb);
    REQUIRE(gjk::intersect(hull, o) == exact::intersect(box, o));
  }
}

TEMPLATE_TEST_CASE("backends test hulls against the world, the robot and the held object", "[collision][convex]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  const Convex knee = read_qhull_hull(hull_file());
  TestType b;
  // A thin wall 0.3 m from the hull's frame: the knee hull (radius < 0.2 m) cannot reach it there.
  b.add_object("wall", Box{Vector3(0.02, 2, 2)}, Isometry3(Eigen::Translation3d(0.3, 0, 0)));
  RobotGeometry g;
  g.links.push_back({0, knee, Isometry3::Identity(), "knee"});
  g.links.push_back({1, knee, Isometry3::Identity(), "knee2"});
  b.set_robot_geometry(g);
  std::vector<Isometry3> frames(2, Isometry3::Identity());
  frames[1].translation() = Vector3(0, 0, 1.0);  // the two hulls far apart
  CHECK_FALSE(b.robot_hits_world(frames));
  CHECK_FALSE(b.robot_hits_self(frames));
  frames[0].translation() = Vector3(0.25, 0, 0);  // into the wall
  CHECK(b.robot_hits_world(frames));
  frames[0].translation() = Vector3::Zero();
  frames[1].translation() = Vector3(0, 0, 0.02);  // the second hull overlaps the first
  CHECK(b.robot_hits_self(frames));
}

TEST_CASE("FclBackend and PrimitiveBackend agree on hull pairs", "[collision][convex]") {
  const Convex knee = read_qhull_hull(hull_file());
  const Convex ankle = read_qhull_hull(std::string(HTAMP_DATA_DIR) + "/robots/jvrc1/convex/R_ANKLE_P_S-ch.txt");
  backends::FclNarrowphase fcl;
  fcl.prepare(knee);
  fcl.prepare(ankle);
  Rng rng(3);
  int hits = 0, misses = 0;
  for (int k = 0; k < 3000; ++k) {
    const PlacedShape a = place(knee, random_pose(rng, 0.2)), c = place(ankle, random_pose(rng, 0.2));
    const bool ours = gjk::intersect(a, c);
    REQUIRE(fcl.intersect(a, c) == ours);
    (ours ? hits : misses)++;
  }
  CHECK(hits > 300);
  CHECK(misses > 300);
}
