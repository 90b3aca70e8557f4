#pragma once
// Exact intersection tests for boxes, spheres and capsules that compute no contacts: the
// separating-axis box-box test, closest points between segments, and segment-box distance.
// Shared by PrimitiveBackend and FclBackend ("use what is fastest where it is exact"). A pair with
// a convex hull goes to GJK (collision/gjk.hpp).

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "htamp/collision/gjk.hpp"
#include "htamp/collision/placed_shape.hpp"

namespace htamp::collision::exact {

/// Added to |R| in the box-box test so that near-parallel edge pairs, whose cross-product axis is
/// almost zero, cannot report a false separation from rounding. It makes the test conservative
/// by about 1e-12 * size, far below the 1e-9 m exactness promise.
inline constexpr double kParallelEps = 1e-12;

/// Box-box overlap by the 15 separating axes (Gottschalk et al. 1996). Touching = overlap.
inline bool box_box(const Vector3& ha, const Matrix3& Ra, const Vector3& pa, const Vector3& hb,
                    const Matrix3& Rb, const Vector3& pb) noexcept {
  const Matrix3 R = Ra.transpose() * Rb;  // b's axes in a's frame
  const Vector3 t = Ra.transpose() * (pb - pa);
  const Matrix3 A = R.cwiseAbs().array() + kParallelEps;
  // a's face axes
  for (int i = 0; i < 3; ++i)
    if (std::abs(t[i]) > ha[i] + A.row(i).dot(hb)) return false;
  // b's face axes
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > A.col(j).dot(ha) + hb[j]) return false;
  // 9 edge-edge axes a_i x b_j
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ha[i1] * A(i2, j) + ha[i2] * A(i1, j);
      const double rb = hb[j1] * A(i, j2) + hb[j2] * A(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

/// The largest normalized separating-axis margin of two boxes: > 0 separated, <= 0 overlapping,
/// 0 touching. Not the Euclidean distance (it is a lower bound of it when > 0); tests use it to
/// tell near-touching cases.
inline double box_box_margin(const Vector3& ha, const Matrix3& Ra, const Vector3& pa,
                             const Vector3& hb, const Matrix3& Rb, const Vector3& pb) noexcept {
  const Vector3 d = pb - pa;
  double best = -std::numeric_limits<double>::infinity();
  auto axis = [&](const Vector3& L) {
    const double n = L.norm();
    if (n < 1e-9) return;
    const Vector3 u = L / n;
    const double ra = (Ra.transpose() * u).cwiseAbs().dot(ha);
    const double rb = (Rb.transpose() * u).cwiseAbs().dot(hb);
    best = std::max(best, std::abs(d.dot(u)) - ra - rb);
  };
  for (int i = 0; i < 3; ++i) axis(Ra.col(i));
  for (int j = 0; j < 3; ++j) axis(Rb.col(j));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) axis(Ra.col(i).cross(Rb.col(j)));
  return best;
}

/// Squared distance from point q to segment [a, b].
inline double point_segment_sq(const Vector3& q, const Vector3& a, const Vector3& b) noexcept {
  const Vector3 ab = b - a;
  const double L2 = ab.squaredNorm();
  double t = L2 > 0 ? (q - a).dot(ab) / L2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (a + t * ab - q).squaredNorm();
}

/// Squared distance between segments [p1, q1] and [p2, q2] (closest points of two segments,
/// clamping one parameter and re-solving for the other; degenerate segments handled).
inline double segment_segment_sq(const Vector3& p1, const Vector3& q1, const Vector3& p2,
                                 const Vector3& q2) noexcept {
  const Vector3 d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double tiny = 1e-30;
  double s = 0, t = 0;
  if (a <= tiny && e <= tiny) return r.squaredNorm();
  if (a <= tiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= tiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > tiny * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p1 + s * d1 - (p2 + t * d2)).squaredNorm();
}

/// Squared distance from point q (box coordinates) to the box [-h, h].
inline double point_box_sq(const Vector3& q, const Vector3& h) noexcept {
  return (q.cwiseAbs() - h).cwiseMax(0.0).squaredNorm();
}

/// Squared distance from segment [a, b] (box coordinates) to the box [-h, h], exactly: the
/// squared distance along the segment is convex and piecewise quadratic in the segment
/// parameter, with at most 6 breakpoints where a coordinate crosses a face plane; each piece is
/// minimized in closed form.
inline double segment_box_sq(const Vector3& a, const Vector3& b, const Vector3& h) noexcept {
  const Vector3 d = b - a;
  std::array<double, 8> ts{};
  int n = 0;
  ts[n++] = 0.0;
  ts[n++] = 1.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0) continue;
    for (double s : {-h[i], h[i]}) {
      const double t = (s - a[i]) / d[i];
      if (t > 0 && t < 1) ts[n++] = t;
    }
  }
  for (int i = 1; i < n; ++i)  // insertion sort: n <= 8
    for (int j = i; j > 0 && ts[j - 1] > ts[j]; --j) std::swap(ts[j - 1], ts[j]);
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k + 1 < n; ++k) {
    const double t0 = ts[k], t1 = ts[k + 1];
    const double tm = 0.5 * (t0 + t1);
    // On this piece each coordinate is below, inside or above its slab: sum the active squares.
    double A = 0, B = 0;
    for (int i = 0; i < 3; ++i) {
      const double x = a[i] + tm * d[i];
      double off;
      if (x > h[i]) off = a[i] - h[i];
      else if (x < -h[i]) off = a[i] + h[i];
      else continue;
      A += d[i] * d[i];
      B += 2.0 * d[i] * off;
    }
    const double t = A > 0 ? std::clamp(-B / (2.0 * A), t0, t1) : t0;
    best = std::min(best, point_box_sq(a + t * d, h));
  }
  return best;
}

/// Exact overlap of two placed shapes among Box, Sphere, Capsule. A Cylinder is treated as the
/// capsule of the same radius and length, which contains it: conservative, never misses a hit.
/// A pair with a Convex hull is tested by GJK, as exact as its header says.
inline bool intersect(const PlacedShape& x, const PlacedShape& y) noexcept {
  if (x.kind == ShapeKind::Convex || y.kind == ShapeKind::Convex) return gjk::intersect(x, y);
  auto rank = [](ShapeKind k) { return k == ShapeKind::Cylinder ? ShapeKind::Capsule : k; };
  const PlacedShape* a = &x;
  const PlacedShape* b = &y;
  ShapeKind ka = rank(a->kind), kb = rank(b->kind);
  if (ka > kb) {  // order so that ka <= kb: Box < Sphere < Capsule
    std::swap(a, b);
    std::swap(ka, kb);
  }
  switch (ka) {
    case ShapeKind::Box:
      switch (kb) {
        case ShapeKind::Box: return box_box(a->half, a->R, a->p, b->half, b->R, b->p);
        case ShapeKind::Sphere: {
          const Vector3 q = a->R.transpose() * (b->p - a->p);
          return point_box_sq(q, a->half) <= b->radius * b->radius;
        }
        default: {
          const Vector3 s0 = a->R.transpose() * (b->axis_start() - a->p);
          const Vector3 s1 = a->R.transpose() * (b->axis_end() - a->p);
          return segment_box_sq(s0, s1, a->half) <= b->radius * b->radius;
        }
      }
    case ShapeKind::Sphere: {
      const double r = a->radius + b->radius;
      if (kb == ShapeKind::Sphere) return (a->p - b->p).squaredNorm() <= r * r;
      return point_segment_sq(a->p, b->axis_start(), b->axis_end()) <= r * r;
    }
    default: {
      const double r = a->radius + b->radius;
      return segment_segment_sq(a->axis_start(), a->axis_end(), b->axis_start(), b->axis_end()) <=
             r * r;
    }
  }
}

}  // namespace htamp::collision::exact
