#pragma once
// A quick proof that no route exists: the disc inscribed in the walking volume's footprint cannot
// get from one stance to the other among the footprints of what stands on the floor.
//
// A route's every pose keeps the walking box clear of the world, and the box, at any heading,
// covers the disc of radius min(depth, width) / 2 about the base (the box is centred there and
// spans the floor to above the head, so it meets whatever stands on the floor where their
// footprints meet). The base's path is therefore a path of that disc's centre through the plane
// less the footprints grown by the radius. DiscReach over-approximates that free plane on a grid,
// a cell blocked only when every point of it is within the radius of a footprint or outside the
// room shrunk by it, and floods it 8-connected: a stance pair it does not connect has no route,
// and the route planner's RRT-connect, which would spend its whole budget finding none, is not
// run. Connected says nothing (the box may still not fit): the planner is asked as before.
//
// DiscDistance measures that disc's shortest path, the length no walk between two stances can
// beat: HumanoidGeometry::reroute holds a final plan's walks to a few per cent more than it
// (GeometryParams::max_detour), so that walking forward does not send the robot the long way.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "htamp/core/angles.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/io/scenario.hpp"

namespace htamp::humanoid {

class DiscReach {
 public:
  /// The free plane of a disc of `radius` inside `room` among `footprints`, on cells of `cell` m.
  DiscReach(const io::Room& room, const std::vector<io::Rect2>& footprints, double radius, double cell = 0.05)
      : x0_(room.min.x()), y0_(room.min.y()), cell_(cell) {
    nx_ = std::max<std::ptrdiff_t>(1, static_cast<std::ptrdiff_t>(std::ceil((room.max.x() - x0_) / cell)));
    ny_ = std::max<std::ptrdiff_t>(1, static_cast<std::ptrdiff_t>(std::ceil((room.max.y() - y0_) / cell)));
    blocked_.assign(static_cast<std::size_t>(nx_ * ny_), 0);
    const double slack = 0.5 * std::sqrt(2.0) * cell + 1e-6;  // centre to corner, and rounding
    const double half = 0.5 * cell + 1e-6;
    for (std::ptrdiff_t j = 0; j < ny_; ++j)
      for (std::ptrdiff_t i = 0; i < nx_; ++i) {
        const Vector2 c(x0_ + (static_cast<double>(i) + 0.5) * cell, y0_ + (static_cast<double>(j) + 0.5) * cell);
        bool b = c.x() + half < room.min.x() + radius || c.x() - half > room.max.x() - radius ||
                 c.y() + half < room.min.y() + radius || c.y() - half > room.max.y() - radius;
        for (std::size_t k = 0; !b && k < footprints.size(); ++k) b = footprints[k].distance(c) + slack < radius;
        blocked_[index(i, j)] = b ? 1 : 0;
      }
  }

  /// False only when no path of the disc joins a and b (then no route does).
  bool may_connect(const Pose2& a, const Pose2& b) const {
    const std::ptrdiff_t ia = cell_x(a.x), ja = cell_y(a.y), ib = cell_x(b.x), jb = cell_y(b.y);
    if (ia == ib && ja == jb) return true;
    if (blocked_[index(ia, ja)] || blocked_[index(ib, jb)]) return true;  // not ours to refuse: the planner decides
    std::vector<std::uint8_t> seen(blocked_.size(), 0);
    std::vector<std::size_t> open{index(ia, ja)};
    seen[open.back()] = 1;
    const std::size_t goal = index(ib, jb);
    while (!open.empty()) {
      const std::size_t at = open.back();
      open.pop_back();
      if (at == goal) return true;
      const std::ptrdiff_t i = static_cast<std::ptrdiff_t>(at) % nx_, j = static_cast<std::ptrdiff_t>(at) / nx_;
      for (std::ptrdiff_t dj = -1; dj <= 1; ++dj)
        for (std::ptrdiff_t di = -1; di <= 1; ++di) {
          const std::ptrdiff_t u = i + di, v = j + dj;
          if (u < 0 || v < 0 || u >= nx_ || v >= ny_) continue;
          const std::size_t n = index(u, v);
          if (seen[n] || blocked_[n]) continue;
          seen[n] = 1;
          open.push_back(n);
        }
    }
    return false;
  }

 private:
  std::size_t index(std::ptrdiff_t i, std::ptrdiff_t j) const { return static_cast<std::size_t>(j * nx_ + i); }
  std::ptrdiff_t cell_x(double x) const {
    return std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(std::floor((x - x0_) / cell_)), 0, nx_ - 1);
  }
  std::ptrdiff_t cell_y(double y) const {
    return std::clamp<std::ptrdiff_t>(static_cast<std::ptrdiff_t>(std::floor((y - y0_) / cell_)), 0, ny_ - 1);
  }

  double x0_, y0_, cell_;
  std::ptrdiff_t nx_ = 1, ny_ = 1;
  std::vector<std::uint8_t> blocked_;
};

/// The length of the shortest path of a disc's centre between two points among footprints grown
/// by its radius, inside the room shrunk by it. Each grown footprint (a rectangle with rounded
/// corners) is taken as the 16-gon that circumscribes it: its sides at the rectangle's sides, its
/// corners cut by tangents, a superset 2 % of the radius wider at the corners, so the answer is
/// never below the true one (but that a path grazing a polygon by less than 1 cm, as at a wall's
/// end, is let through) and above it by about 5 mm per corner passed. Shortest paths among convex
/// obstacles run from corner to corner: A* (the straight line to the goal as its estimate) over
/// the polygons' corners, their mutual visibility tested when first needed and kept for the next
/// query. Infinity where no path exists, an end inside a grown footprint included.
class DiscDistance {
 public:
  DiscDistance(const io::Room& room, const std::vector<io::Rect2>& footprints, double radius) {
    constexpr int sides = 16;
    const double vertex = radius / std::cos(pi / sides);  // the 16-gon's corners, its sides at `radius`
    for (const io::Rect2& f : footprints) {
      Polygon poly;
      const Vector2 ux = f.axis_x(), uy = f.axis_y(), c = f.center();
      for (int k = 0; k < sides; ++k) {
        const double a = (k + 0.5) * 2 * pi / sides;  // in the rectangle's frame
        const double sx = std::cos(a) > 0 ? 1.0 : -1.0, sy = std::sin(a) > 0 ? 1.0 : -1.0;
        poly[static_cast<std::size_t>(k)] = c + ux * (sx * f.half.x() + vertex * std::cos(a)) + uy * (sy * f.half.y() + vertex * std::sin(a));
      }
      polygons_.push_back(poly);
    }
    const double x0 = room.min.x() + radius, x1 = room.max.x() - radius;
    const double y0 = room.min.y() + radius, y1 = room.max.y() - radius;
    for (const Polygon& poly : polygons_)
      for (const Vector2& q : poly)
        if (q.x() >= x0 && q.x() <= x1 && q.y() >= y0 && q.y() <= y1 && !inside_any(q)) corners_.push_back(q);
    seen_.assign(corners_.size() * corners_.size(), unknown);
  }

  /// The disc's shortest path from a to b (planar); infinity when there is none.
  double shortest(const Vector2& a, const Vector2& b) {
    if (inside_any(a) || inside_any(b)) return std::numeric_limits<double>::infinity();
    if (clear(a, b)) return (b - a).norm();
    // Nodes: the corners, then a, then b; a's and b's sight lines are tested as they are needed.
    const std::size_t n = corners_.size(), from = n, to = n + 1;
    const auto at = [&](std::size_t i) -> const Vector2& { return i == from ? a : i == to ? b : corners_[i]; };
    const auto visible = [&](std::size_t i, std::size_t j) {
      if (i >= n || j >= n) return clear(at(i), at(j));
      signed char& s = seen_[i * n + j];
      if (s == unknown) s = seen_[j * n + i] = clear(corners_[i], corners_[j]) ? 1 : 0;
      return s == 1;
    };
    std::vector<double> dist(n + 2, std::numeric_limits<double>::infinity());
    std::vector<char> done(n + 2, 0);
    using Item = std::pair<double, std::size_t>;  // distance so far plus the straight line to b (A*)
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    dist[from] = 0;
    open.push({(b - a).norm(), from});
    while (!open.empty()) {
      const std::size_t i = open.top().second;
      open.pop();
      if (done[i]) continue;
      if (i == to) return dist[to];
      done[i] = 1;
      for (std::size_t j = 0; j < n + 2; ++j) {
        if (done[j] || j == from) continue;
        const double d = dist[i] + (at(j) - at(i)).norm();
        if (d < dist[j] && visible(i, j)) {
          dist[j] = d;
          open.push({d + (b - at(j)).norm(), j});
        }
      }
    }
    return std::numeric_limits<double>::infinity();
  }

 private:
  using Polygon = std::array<Vector2, 16>;  // counter-clockwise
  static constexpr signed char unknown = -1;
  static constexpr double graze = 0.01;  // m of a segment inside a polygon that still passes

  static double cross(const Vector2& u, const Vector2& v) { return u.x() * v.y() - u.y() * v.x(); }
  bool inside_any(const Vector2& q) const {
    for (const Polygon& poly : polygons_) {
      bool in = true;
      for (std::size_t k = 0; k < poly.size() && in; ++k) {
        const Vector2 e = poly[(k + 1) % poly.size()] - poly[k];
        in = cross(e, q - poly[k]) > graze * e.norm();
      }
      if (in) return true;
    }
    return false;
  }
  // The segment a -> b passes every polygon, or cuts less than `graze` of one (Cyrus-Beck clip).
  bool clear(const Vector2& a, const Vector2& b) const {
    const Vector2 d = b - a;
    const double len = d.norm();
    for (const Polygon& poly : polygons_) {
      double t0 = 0, t1 = 1;
      for (std::size_t k = 0; k < poly.size() && t1 - t0 > 0; ++k) {
        const Vector2 e = poly[(k + 1) % poly.size()] - poly[k];
        const double num = cross(e, a - poly[k]), den = cross(e, d);  // inside: num + t den > 0
        if (std::abs(den) < 1e-15) {
          if (num <= 0) t1 = t0;  // parallel, outside this side
        } else if (den > 0) {
          t0 = std::max(t0, -num / den);
        } else {
          t1 = std::min(t1, -num / den);
        }
      }
      if ((t1 - t0) * len > graze) return false;
    }
    return true;
  }

  std::vector<Polygon> polygons_;
  std::vector<Vector2> corners_;
  std::vector<signed char> seen_;  // corners' mutual visibility: unknown, 0, 1
};

}  // namespace htamp::humanoid
