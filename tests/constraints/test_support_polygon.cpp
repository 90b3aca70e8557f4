#include <catch2/catch.hpp>

#include <algorithm>
#include <vector>

#include "htamp/constraints/support_polygon.hpp"
#include "htamp/core/angles.hpp"
#include "htamp/core/random.hpp"

using namespace htamp;
using namespace htamp::constraints;

namespace {

// DRC-HUBO sole contact rectangles (docs/drchubo-model.md), right mirrored in y.
const SoleRectangle left_sole{-0.0758, 0.1368, -0.0670, 0.0770};
const SoleRectangle right_sole = left_sole.mirrored_in_y();

Isometry3 planar(double x, double y, double yaw) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  T.translation() = Vector3(x, y, 0);
  return T;
}

// Every expected vertex is a polygon vertex and vice versa (order: counter-clockwise, any start).
bool same_vertices(const SupportPolygon& poly, const std::vector<Vector2>& expected) {
  if (poly.size != static_cast<int>(expected.size())) return false;
  for (const Vector2& e : expected) {
    bool found = false;
    for (int i = 0; i < poly.size; ++i) found = found || (poly[i] - e).norm() < 1e-12;
    if (!found) return false;
  }
  return true;
}

bool is_ccw_convex(const SupportPolygon& poly) {
  for (int i = 0; i < poly.size; ++i) {
    const Vector2 a = poly[i], b = poly[(i + 1) % poly.size], c = poly[(i + 2) % poly.size];
    if ((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x() <= 0) return false;
  }
  return true;
}

std::vector<Vector2> corners(const Isometry3& T, const SoleRectangle& r) {
  std::vector<Vector2> out;
  for (double x : {r.x_min, r.x_max})
    for (double y : {r.y_min, r.y_max}) out.push_back((T * Vector3(x, y, 0)).head<2>());
  return out;
}

}  // namespace

TEST_CASE("convex hull drops interior, collinear and repeated points", "[constraints][balance]") {
  const std::vector<Vector2> pts{{0, 0}, {1, 0}, {0.5, 0}, {1, 1}, {0, 1}, {0.5, 0.5},
                                 {1, 1}, {0, 0.3}, {0.2, 0.9}};
  const SupportPolygon h = convex_hull(pts);
  CHECK(same_vertices(h, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  CHECK(is_ccw_convex(h));
  CHECK(area(h) == Approx(1.0));
  CHECK(convex_hull(std::vector<Vector2>{{1, 2}}).size == 1);
  CHECK(convex_hull(std::vector<Vector2>{{1, 2}, {1, 2}}).size == 1);
  CHECK(convex_hull(std::vector<Vector2>{{0, 0}, {1, 1}, {2, 2}}).size == 2);
  CHECK(convex_hull(std::vector<Vector2>{}).size == 0);
  CHECK_THROWS_AS(convex_hull(std::vector<Vector2>(max_support_points + 1, Vector2::Zero())), Error);
}

TEST_CASE("support polygon: soles side by side", "[constraints][balance]") {
  const SupportPolygon p = support_polygon(planar(0, 0.1, 0), left_sole, planar(0, -0.1, 0), right_sole);
  CHECK(same_vertices(p, {{-0.0758, -0.177}, {0.1368, -0.177}, {0.1368, 0.177}, {-0.0758, 0.177}}));
  CHECK(is_ccw_convex(p));
  CHECK(area(p) == Approx(0.2126 * 0.354));
  CHECK((centroid(p) - Vector2(0.0305, 0.0)).norm() < 1e-12);
  // Depth at the centroid: the nearer edges are the front and back, 0.1063 away.
  CHECK(signed_distance(p, centroid(p)).distance == Approx(-0.1063));
  CHECK(is_balanced(Vector3(0.0305, 0.0, 0.9), p, 0.1));
  CHECK_FALSE(is_balanced(Vector3(0.0305, 0.0, 0.9), p, 0.11));
  CHECK_FALSE(is_balanced(Vector3(0.2, 0.0, 0.9), p));
  CHECK((balance_error(Vector3(0.1, 0.05, 0.9), p) - Vector2(-0.0695, -0.05)).norm() < 1e-12);
}

TEST_CASE("support polygon: one foot forward", "[constraints][balance]") {
  const SupportPolygon p = support_polygon(planar(0.2, 0.1, 0), left_sole, planar(0, -0.1, 0), right_sole);
  // Hand-computed: left corners x in {0.1242, 0.3368}, y in {0.033, 0.177}; right x in
  // {-0.0758, 0.1368}, y in {-0.177, -0.033}; the inner corners (0.1368, -0.033), (0.1242, 0.033)
  // fall inside.
  CHECK(same_vertices(p, {{-0.0758, -0.177}, {0.1368, -0.177}, {0.3368, 0.033}, {0.3368, 0.177},
                          {0.1242, 0.177}, {-0.0758, -0.033}}));
  CHECK(is_ccw_convex(p));
  // Shoelace by hand: the 6-gon split into the rectangle-like parts.
  const double expected_area = 0.5 * std::abs(
      (-0.0758 * -0.177 - 0.1368 * -0.177) + (0.1368 * 0.033 - 0.3368 * -0.177) +
      (0.3368 * 0.177 - 0.3368 * 0.033) + (0.3368 * 0.177 - 0.1242 * 0.177) +
      (0.1242 * -0.033 - -0.0758 * 0.177) + (-0.0758 * -0.177 - -0.0758 * -0.033));
  CHECK(area(p) == Approx(expected_area));
  CHECK(contains(p, centroid(p)));
  CHECK_FALSE(contains(p, Vector2(0.3, -0.1)));  // in the bounding box, outside the hull
}

TEST_CASE("support polygon: rotated feet and a single foot", "[constraints][balance]") {
  // One foot turned 90 degrees at the origin: x' = -y, y' = x.
  const SupportPolygon one = support_polygon(planar(0, 0, pi / 2), left_sole);
  CHECK(same_vertices(one, {{-0.077, -0.0758}, {0.067, -0.0758}, {0.067, 0.1368}, {-0.077, 0.1368}}));
  CHECK(area(one) == Approx(0.2126 * 0.144));
  CHECK((centroid(one) - Vector2(-0.005, 0.0305)).norm() < 1e-12);
  CHECK(is_balanced(Vector3(-0.005, 0.0305, 0.8), one, 0.07));
  CHECK_FALSE(is_balanced(Vector3(-0.005, 0.0305, 0.8), one, 0.075));

  // Feet splayed +-0.3 rad and staggered: hull properties against the corner points.
  Rng rng(5);
  for (int k = 0; k < 50; ++k) {
    const Isometry3 L = planar(uniform(rng, -0.2, 0.2), uniform(rng, 0.08, 0.3), uniform(rng, -0.6, 0.6));
    const Isometry3 R = planar(uniform(rng, -0.2, 0.2), uniform(rng, -0.3, -0.08), uniform(rng, -0.6, 0.6));
    const SupportPolygon p = support_polygon(L, left_sole, R, right_sole);
    REQUIRE(is_ccw_convex(p));
    std::vector<Vector2> all = corners(L, left_sole);
    for (const Vector2& c : corners(R, right_sole)) all.push_back(c);
    for (const Vector2& c : all) CHECK(signed_distance(p, c).distance <= 1e-12);
    for (int i = 0; i < p.size; ++i) {
      const bool is_corner = std::any_of(all.begin(), all.end(),
                                         [&](const Vector2& c) { return (c - p[i]).norm() < 1e-12; });
      CHECK(is_corner);
    }
    CHECK(area(p) >= 2 * 0.2126 * 0.144 - 1e-9);  // the feet do not overlap here
  }
  // A tilted sole projects shorter: pitched by 0.2 rad, the x extent scales by cos(0.2).
  Isometry3 tilted = Isometry3::Identity();
  tilted.linear() = Eigen::AngleAxisd(0.2, Vector3::UnitY()).toRotationMatrix();
  CHECK(area(support_polygon(tilted, left_sole)) == Approx(0.2126 * 0.144 * std::cos(0.2)));
}

TEST_CASE("signed distance: hand-computed values on a square", "[constraints][balance]") {
  const SupportPolygon sq = convex_hull(std::vector<Vector2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  SignedDistance s = signed_distance(sq, {0.5, 0.5});
  CHECK(s.distance == Approx(-0.5));
  s = signed_distance(sq, {0.2, 0.6});
  CHECK(s.distance == Approx(-0.2));
  CHECK((s.gradient - Vector2(-1, 0)).norm() < 1e-12);
  s = signed_distance(sq, {2.0, 0.5});
  CHECK(s.distance == Approx(1.0));
  CHECK((s.gradient - Vector2(1, 0)).norm() < 1e-12);
  s = signed_distance(sq, {2.0, 2.0});
  CHECK(s.distance == Approx(std::sqrt(2.0)));
  CHECK((s.gradient - Vector2(1, 1).normalized()).norm() < 1e-12);
  s = signed_distance(sq, {0.5, 0.0});
  CHECK(s.distance == Approx(0.0).margin(1e-15));
  CHECK((centroid(sq) - Vector2(0.5, 0.5)).norm() < 1e-15);
  // Degenerate supports: a point and a segment have no inside.
  const SupportPolygon pt = convex_hull(std::vector<Vector2>{{1, 1}});
  CHECK(signed_distance(pt, {1, 4}).distance == Approx(3.0));
  const SupportPolygon seg = convex_hull(std::vector<Vector2>{{0, 0}, {2, 0}});
  CHECK(signed_distance(seg, {1, -0.5}).distance == Approx(0.5));
  CHECK((signed_distance(seg, {1, -0.5}).gradient - Vector2(0, -1)).norm() < 1e-12);
  CHECK((centroid(seg) - Vector2(1, 0)).norm() < 1e-15);
  CHECK_FALSE(is_balanced(Vector3(1, 0, 1), seg));
  CHECK_FALSE(is_balanced(Vector3(0, 0, 1), SupportPolygon{}));
  CHECK_THROWS_AS(centroid(SupportPolygon{}), Error);
}

TEST_CASE("signed distance gradient matches finite differences", "[constraints][balance]") {
  const SupportPolygon p = support_polygon(planar(0.2, 0.1, 0.3), left_sole, planar(0, -0.1, -0.2), right_sole);
  Rng rng(99);
  constexpr double h = 1e-6;
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Vector2 q(uniform(rng, -0.4, 0.6), uniform(rng, -0.5, 0.5));
    const SignedDistance s = signed_distance(p, q);
    const Vector2 fd((signed_distance(p, q + Vector2(h, 0)).distance -
                      signed_distance(p, q - Vector2(h, 0)).distance) / (2 * h),
                     (signed_distance(p, q + Vector2(0, h)).distance -
                      signed_distance(p, q - Vector2(0, h)).distance) / (2 * h));
    // Skip the kinks (medial axis inside, the boundary itself) where no gradient exists.
    const Vector2 fd1((signed_distance(p, q + Vector2(h, 0)).distance - s.distance) / h,
                      (signed_distance(p, q + Vector2(0, h)).distance - s.distance) / h);
    if ((fd - fd1).norm() > 1e-4 || std::abs(s.distance) < 1e-5) continue;
    ++checked;
    INFO("point " << q.transpose() << " distance " << s.distance);
    CHECK((s.gradient - fd).norm() < 1e-6);
    CHECK(s.gradient.norm() == Approx(1.0));
  }
  CHECK(checked > 1800);
}

TEST_CASE("centroid of a rectangle and of a triangle", "[constraints][balance]") {
  const SupportPolygon rect = support_polygon(planar(1.0, 2.0, 0.7), SoleRectangle{-1.0, 3.0, -0.5, 0.5});
  const Vector2 expected = (planar(1.0, 2.0, 0.7) * Vector3(1.0, 0.0, 0.0)).head<2>();
  CHECK((centroid(rect) - expected).norm() < 1e-12);
  CHECK(area(rect) == Approx(4.0));
  const SupportPolygon tri = convex_hull(std::vector<Vector2>{{0, 0}, {3, 0}, {0, 3}});
  CHECK((centroid(tri) - Vector2(1, 1)).norm() < 1e-12);
}
