#pragma once
// Two yardsticks for a plan's walks, computed by the benchmarks from the scenario and the plan file
// alone (none of the planner's own geometry), so that they judge the planner rather than echo it:
//  - footstep_bound(route): the footsteps of walking the route's polyline as a humanoid walks it:
//    for each segment, turn on the spot to face along it (or straight away from it, stepping
//    backwards, whichever is fewer steps), walk it in full steps, and at the end turn to the
//    route's final heading and square up. Where the walking volume's footprint fits between the
//    walls neither facing along the segment nor away from it (a passage narrower than the volume
//    is wide), that stretch is walked at the heading that fits there and costs the fewest steps. A
//    plan's footsteps over the sum of its routes' bounds says how much it sidesteps and shuffles
//    where it need not.
//  - shortest_disc_route(from, to): the shortest path of the disc inscribed in the plan file's
//    walking box among the footprints of the obstacles, tables and the force fields on at that
//    point of the plan, inside the room. Each footprint grown by the disc is replaced by a polygon
//    inscribed in it (a subset), so the visibility-graph path is never longer than the disc's true
//    shortest one. A lower bound for the plan's box, which is centred on the base and so covers
//    more than the robot's walking volume (the DRC-HUBO's reaches 0.33 m ahead of the base and
//    0.18 m behind): the volume itself may pass where that disc does not.
//  - BodyRouteBound: a lower bound for the walking volume itself (its planar box about the base,
//    taken from the robot), which turns only where it fits.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <string>
#include <vector>

#include "htamp/core/angles.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/io/plan.hpp"
#include "htamp/io/replay.hpp"
#include "htamp/io/scenario.hpp"
#include "htamp/walking/footsteps.hpp"

namespace htamp::bench {

/// Footsteps of walking `route` facing along each segment (or away from it), turning on the spot
/// between segments and to the final heading, plus the step that squares the feet up. `fits(p)`
/// says whether the walking volume may stand at p. Where it fits at neither heading along a
/// segment (checked every centimetre), that stretch is walked at whatever heading fits there and
/// costs the fewest steps, each centimetre at its own best heading (forward, backward and lateral
/// step limits), and the stretch is turned to at the heading of its middle.
template <class Fits>
double footstep_bound(const std::vector<htamp::Pose2>& route, const htamp::walking::FootstepParams& p, Fits fits) {
  using htamp::angle_difference;
  using htamp::pi;
  using htamp::wrap_angle;
  if (route.size() < 2) return 0;
  // Per heading choice (0 and 1: the two headings a stretch may be walked at) the fewest steps so
  // far, and the heading it ends at.
  std::array<double, 2> best{0, std::numeric_limits<double>::infinity()};
  std::array<double, 2> heading{route.front().yaw, route.front().yaw};
  bool moved = false;
  const auto turn_steps = [&](double a, double b) { return std::ceil(std::abs(angle_difference(a, b)) / p.max_turn - 1e-9); };
  const auto walk_stretch = [&](const std::array<double, 2>& face, const std::array<double, 2>& walk) {
    std::array<double, 2> next{};
    for (int k = 0; k < 2; ++k) {
      next[k] = std::numeric_limits<double>::infinity();
      for (int j = 0; j < (moved ? 2 : 1); ++j)
        next[k] = std::min(next[k], best[j] + turn_steps(heading[j], face[k]) + walk[k]);
    }
    best = next;
    heading = face;
    moved = true;
  };
  // Steps per metre of travel at angle psi to the heading, and the psi in [0, pi] (either side)
  // that fits at (x, y) and costs the fewest; pure sideways when none fits (the plan stood there).
  const auto per_metre = [&](double psi) {
    const double c = std::cos(psi);
    return std::max(c >= 0 ? c / p.max_forward : -c / p.max_backward, std::abs(std::sin(psi)) / p.max_lateral);
  };
  const auto best_psi = [&](double x, double y, double along) {
    double arg = 0.5 * pi, cost = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 90; ++k) {
      const double psi = k * pi / 90;
      const double c = per_metre(psi);
      if (c < cost && (fits(htamp::Pose2{x, y, wrap_angle(along - psi)}) || fits(htamp::Pose2{x, y, wrap_angle(along + psi)})))
        arg = psi, cost = c;
    }
    return std::pair{arg, std::isfinite(cost) ? cost : per_metre(0.5 * pi)};
  };
  constexpr double sample = 0.01;         // m between the fit checks along a segment
  constexpr double end_clearance = 0.3;   // m from either end of the route where no passage is taken
  for (std::size_t i = 1; i < route.size(); ++i) {
    const double dx = route[i].x - route[i - 1].x, dy = route[i].y - route[i - 1].y, d = std::hypot(dx, dy);
    if (d < 1e-6) continue;
    const double along = std::atan2(dy, dx);
    const int n = std::max(1, static_cast<int>(std::ceil(d / sample)));
    const auto point = [&](int k) {
      const double t = (k + 0.5) / n;
      return std::pair{route[i - 1].x + t * dx, route[i - 1].y + t * dy};
    };
    // A passage: blocked at both headings along the segment, away from the route's ends (by a
    // stance the plan chooses how to come in, and the forward walk and turns are what it owes).
    const auto blocked = [&](int k) {
      const auto [x, y] = point(k);
      if (std::hypot(x - route.front().x, y - route.front().y) < end_clearance ||
          std::hypot(x - route.back().x, y - route.back().y) < end_clearance)
        return false;
      return !fits(htamp::Pose2{x, y, along}) && !fits(htamp::Pose2{x, y, wrap_angle(along + pi)});
    };
    // Stretches of the segment: runs of samples blocked at both headings along it, or not.
    int k0 = 0;
    bool run_blocked = blocked(0);
    for (int k = 1; k <= n; ++k) {
      const bool b = k < n && blocked(k);
      if (k < n && b == run_blocked) continue;
      const double length = d * (k - k0) / n;
      if (!run_blocked) {
        walk_stretch({along, wrap_angle(along + pi)},
                     {std::ceil(length / p.max_forward - 1e-9), std::ceil(length / p.max_backward - 1e-9)});
      } else {
        double steps = 0;
        for (int j = k0; j < k; ++j) {
          const auto [x, y] = point(j);
          steps += (d / n) * best_psi(x, y, along).second;
        }
        const auto [x, y] = point((k0 + k) / 2);
        const double psi = best_psi(x, y, along).first;
        const double walk = std::ceil(steps - 1e-9);
        walk_stretch({wrap_angle(along - psi), wrap_angle(along + psi)}, {walk, walk});
      }
      k0 = k;
      run_blocked = b;
    }
  }
  if (!moved) return turn_steps(route.front().yaw, route.back().yaw) + 1;
  return std::min(best[0] + turn_steps(heading[0], route.back().yaw), best[1] + turn_steps(heading[1], route.back().yaw)) + 1;
}
inline double footstep_bound(const std::vector<htamp::Pose2>& route, const htamp::walking::FootstepParams& p) {
  return footstep_bound(route, p, [](const htamp::Pose2&) { return true; });
}

/// Whether the plan's walking footprint (its box about the base frame, or its disc) stands at `at`
/// inside the room, clear of the walls: the obstacles and the force fields on in `w` that are at
/// least `wall_height` tall. Lower ones (tables, pedestals) are left out: the planner checks the
/// volume in 3-D, and the arms may reach over them, so a footprint test there would call blocked
/// what the robot can walk. This makes the test never stricter than the planner's check.
inline constexpr double wall_height = 1.8;  // m: nothing of a standing humanoid passes over it
inline bool footprint_fits(const htamp::io::Scenario& sc, const htamp::io::WorldState& w,
                           const htamp::io::WalkingGeometry& g, const htamp::Pose2& at) {
  if (!g.box) return true;  // a disc turns freely: it never needs to sidestep
  const htamp::io::Rect2 body{at, htamp::Vector2(0.5 * (*g.box)[0], 0.5 * (*g.box)[1]), 0.0};
  for (const htamp::Vector2& c : body.corners())
    if (c.x() < sc.room.min.x() || c.x() > sc.room.max.x() || c.y() < sc.room.min.y() || c.y() > sc.room.max.y()) return false;
  for (const auto& o : sc.obstacles)
    if (o.size.z() >= wall_height && htamp::io::overlaps(body, htamp::io::footprint(o))) return false;
  for (const auto& f : sc.force_fields)
    if (auto it = w.force_fields.find(f.name); it != w.force_fields.end() && it->second && f.size.z() >= wall_height &&
                                                htamp::io::overlaps(body, htamp::io::footprint(f)))
      return false;
  return true;
}

namespace detail_quality {
using V2 = htamp::Vector2;
inline double cross(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// A convex polygon, counter-clockwise.
using Polygon = std::vector<V2>;

/// The footprint rectangle grown by r, as a polygon inscribed in the rounded rectangle: each corner
/// arc by the chords through 4 points on it (so the polygon lies inside the true grown footprint).
inline Polygon grown(const htamp::io::Rect2& rect, double r) {
  Polygon out;
  const V2 ax = rect.axis_x(), ay = rect.axis_y(), c = rect.center();
  const double hx = rect.half.x(), hy = rect.half.y();
  const std::array<std::array<double, 2>, 4> corners{{{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}}};
  for (int k = 0; k < 4; ++k) {
    const double a0 = k * 0.5 * htamp::pi;  // the arc of corner k spans [a0, a0 + pi/2] in the rectangle's frame
    for (int j = 0; j <= 3; ++j) {
      const double a = a0 + j * htamp::pi / 6;
      const double u = corners[static_cast<std::size_t>(k)][0] + r * std::cos(a);
      const double v = corners[static_cast<std::size_t>(k)][1] + r * std::sin(a);
      out.push_back(c + u * ax + v * ay);
    }
  }
  return out;
}

/// The segment a -> b passes through the polygon's interior over more than `eps` of its length.
inline bool crosses(const Polygon& poly, const V2& a, const V2& b, double eps = 1e-6) {
  const V2 d = b - a;
  double t0 = 0, t1 = 1;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const V2 e = poly[(i + 1) % poly.size()] - poly[i];
    // Inside is to the left of each edge: cross(e, x - p) > 0.
    const double num = cross(e, a - poly[i]), den = cross(e, d);
    if (std::abs(den) < 1e-15) {
      if (num <= 1e-12 * e.norm()) return false;  // parallel and outside (or on) this edge
      continue;
    }
    const double t = -num / den;
    if (den > 0) t0 = std::max(t0, t);
    else t1 = std::min(t1, t);
    if (t1 - t0 <= 0) return false;
  }
  return (t1 - t0) * d.norm() > eps;
}
}  // namespace detail_quality

/// The shortest path of a disc of radius `r` from `from` to `to` (planar) among the footprints of
/// the world in state `w` (obstacles, tables, enabled force fields), its centre inside the room
/// shrunk by r; a lower bound on any walkable route's planar length. Infinity when none exists
/// in the visibility graph.
inline double shortest_disc_route(const htamp::io::Scenario& sc, const htamp::io::WorldState& w, double r,
                                  const htamp::Pose2& from, const htamp::Pose2& to) {
  using namespace detail_quality;
  std::vector<Polygon> obstacles;
  for (const auto& o : sc.obstacles) obstacles.push_back(grown(htamp::io::footprint(o), r));
  for (const auto& t : sc.tables) obstacles.push_back(grown(htamp::io::footprint(t), r));
  for (const auto& f : sc.force_fields)
    if (auto it = w.force_fields.find(f.name); it != w.force_fields.end() && it->second)
      obstacles.push_back(grown(htamp::io::footprint(f), r));
  const double x0 = sc.room.min.x() + r, x1 = sc.room.max.x() - r, y0 = sc.room.min.y() + r, y1 = sc.room.max.y() - r;
  std::vector<V2> nodes{V2(from.x, from.y), V2(to.x, to.y)};
  const auto inside_any = [&](const V2& q) {
    for (const Polygon& poly : obstacles) {
      bool in = true;
      for (std::size_t i = 0; i < poly.size() && in; ++i)
        in = cross(poly[(i + 1) % poly.size()] - poly[i], q - poly[i]) > 1e-9;
      if (in) return true;
    }
    return false;
  };
  for (const Polygon& poly : obstacles)
    for (const V2& q : poly)
      if (q.x() >= x0 && q.x() <= x1 && q.y() >= y0 && q.y() <= y1 && !inside_any(q)) nodes.push_back(q);
  const auto visible = [&](const V2& a, const V2& b) {
    for (const Polygon& poly : obstacles)
      if (crosses(poly, a, b)) return false;
    return true;
  };
  // Dijkstra over the visibility graph, edges tested when a node is settled.
  const std::size_t n = nodes.size();
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<char> done(n, 0);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[0] = 0;
  open.push({0, 0});
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    if (done[i]) continue;
    done[i] = 1;
    if (i == 1) return d;
    for (std::size_t j = 0; j < n; ++j) {
      if (done[j]) continue;
      const double nd = d + (nodes[j] - nodes[i]).norm();
      if (nd < dist[j] && visible(nodes[i], nodes[j])) {
        dist[j] = nd;
        open.push({nd, j});
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

/// The walking body's planar footprint about the base frame: x (forward) from `back` to `front`,
/// y within +-half_width. The robot's walking volume, which is not centred on the base in x
/// (the DRC-HUBO's reaches 0.33 m ahead of the base and 0.18 m behind it).
struct BodyFootprint {
  double back = 0, front = 0, half_width = 0;
};

/// A lower bound, up to the grid's resolution, on the planar length of any route of the walking
/// body between two stances, at any headings along the way (sidestepping and turning on the spot
/// allowed): the body may only turn where it fits. This is what the disc misses: a stance facing
/// a table edge from 0.4 m cannot turn there, and a passage narrower than the body is passed
/// facing across it.
///  - The body is replaced by five discs inside it, along its width (a subset of it).
///  - Poses are cells of `cell` metres times 64 heading bins. A cell and bin is blocked when one
///    of those discs, shrunk by how far it moves over the cell and the bin, overlaps an obstacle,
///    a table, an enabled force field or the room's edge: every pose in a blocked cell and bin
///    collides, so the free ones hold every collision-free pose (a superset).
///  - Within a cell the body turns for nothing through free bins; it moves to one of the 16
///    neighbouring cells (8 adjacent, 8 a knight's move away) at a heading free in both.
///  - The shortest such path (A*, Euclidean distances between cell centres), divided by 1.0275
///    (the most a 16-neighbour path is longer than the straight line) less a cell's diagonal at
///    the ends; never less than the straight line between the ends.
/// Where the body's heading is free it is looser than the disc's path: its discs are smaller
/// than the plan file's disc and the grid costs it a few per cent; where the body must turn, or
/// pass a gap facing across it, it is tighter.
class BodyRouteBound {
 public:
  static constexpr int bins = 64;

  BodyRouteBound(const htamp::io::Scenario& sc, const htamp::io::WorldState& w, const BodyFootprint& body,
                 double cell = 0.025)
      : h_(cell), x0_(sc.room.min.x()), y0_(sc.room.min.y()) {
    nx_ = static_cast<int>(std::ceil((sc.room.max.x() - x0_) / h_));
    ny_ = static_cast<int>(std::ceil((sc.room.max.y() - y0_) / h_));
    std::vector<htamp::io::Rect2> rects;
    for (const auto& o : sc.obstacles) rects.push_back(htamp::io::footprint(o));
    for (const auto& t : sc.tables) rects.push_back(htamp::io::footprint(t));
    for (const auto& f : sc.force_fields)
      if (auto it = w.force_fields.find(f.name); it != w.force_fields.end() && it->second)
        rects.push_back(htamp::io::footprint(f));
    // Distance to the nearest obstacle or the room's edge (negative outside the room), on a grid
    // of g metres: at any point it is at most the nearest grid point's value plus g / sqrt 2.
    const double g = 0.01;
    const int fx = static_cast<int>(std::ceil((sc.room.max.x() - x0_) / g)) + 1;
    const int fy = static_cast<int>(std::ceil((sc.room.max.y() - y0_) / g)) + 1;
    std::vector<float> field(static_cast<std::size_t>(fx) * static_cast<std::size_t>(fy));
    for (int j = 0; j < fy; ++j)
      for (int i = 0; i < fx; ++i) {
        const double x = x0_ + i * g, y = y0_ + j * g;
        double d = std::min({x - sc.room.min.x(), sc.room.max.x() - x, y - sc.room.min.y(), sc.room.max.y() - y});
        for (const auto& r : rects) {
          const htamp::Vector2 v(x - r.pose.x, y - r.pose.y);
          const double u = std::abs(v.dot(r.axis_x())) - r.half.x(), t = std::abs(v.dot(r.axis_y())) - r.half.y();
          d = std::min(d, std::hypot(std::max(u, 0.0), std::max(t, 0.0)));
        }
        field[static_cast<std::size_t>(j) * static_cast<std::size_t>(fx) + static_cast<std::size_t>(i)] = static_cast<float>(d);
      }
    const auto clearance = [&](double x, double y) {  // an upper bound on the distance at (x, y)
      const int i = std::clamp(static_cast<int>(std::lround((x - x0_) / g)), 0, fx - 1);
      const int j = std::clamp(static_cast<int>(std::lround((y - y0_) / g)), 0, fy - 1);
      const double snapped = std::hypot(x - (x0_ + i * g), y - (y0_ + j * g));
      return field[static_cast<std::size_t>(j) * static_cast<std::size_t>(fx) + static_cast<std::size_t>(i)] + snapped;
    };
    // The discs: radius half the body's depth, centres on its mid-line across its width.
    const double radius = 0.5 * (body.front - body.back), mid = 0.5 * (body.front + body.back);
    std::array<htamp::Vector2, 5> centres{};
    for (int m = 0; m < 5; ++m)
      centres[static_cast<std::size_t>(m)] = htamp::Vector2(mid, (m - 2) * 0.5 * std::max(0.0, body.half_width - radius));
    // Each disc shrunk by the most its centre moves over a cell (half its diagonal) and a bin
    // (a chord of half the bin's width): inside the body at every pose of the cell and bin.
    const double half_bin = htamp::pi / bins;
    std::array<double, 5> shrunk{};
    for (std::size_t m = 0; m < centres.size(); ++m)
      shrunk[m] = radius - h_ / std::sqrt(2.0) - 2 * centres[m].norm() * std::sin(0.5 * half_bin);
    for (int k = 0; k < bins; ++k) {
      cos_[static_cast<std::size_t>(k)] = std::cos(bin_yaw(k));
      sin_[static_cast<std::size_t>(k)] = std::sin(bin_yaw(k));
    }
    masks_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), 0);
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const double x = x0_ + (i + 0.5) * h_, y = y0_ + (j + 0.5) * h_;
        std::uint64_t mask = 0;
        for (int k = 0; k < bins; ++k) {
          const double c = cos_[static_cast<std::size_t>(k)], sn = sin_[static_cast<std::size_t>(k)];
          bool blocked = false;
          for (std::size_t m = 0; m < centres.size() && !blocked; ++m) {
            const htamp::Vector2& p = centres[m];
            blocked = clearance(x + c * p.x() - sn * p.y(), y + sn * p.x() + c * p.y()) < shrunk[m];
          }
          if (!blocked) mask |= std::uint64_t{1} << k;
        }
        masks_[index(i, j)] = mask;
      }
    // A search node is a cell and a set of headings reachable from each other by turning there:
    // a run of free bins around the circle (at most four per cell kept apart; more are merged,
    // which only lets the body turn more freely).
    runs_.assign(masks_.size(), {});
    count_.assign(masks_.size(), 0);
    for (std::size_t c = 0; c < masks_.size(); ++c) {
      const std::uint64_t m = masks_[c];
      const auto add = [&](std::uint64_t run) {
        if (count_[c] < 4) runs_[c][count_[c]++] = run;
        else runs_[c][3] |= run;
      };
      if (m == ~std::uint64_t{0}) add(m);
      if (m == 0 || m == ~std::uint64_t{0}) continue;
      // Sweep from just after a blocked bin, so that no run wraps round unseen.
      int first = 0;
      while (m >> first & 1) ++first;
      std::uint64_t run = 0;
      for (int step = 1; step <= bins; ++step) {
        const int k = (first + step) % bins;
        if (m >> k & 1) {
          run |= std::uint64_t{1} << k;
        } else if (run) {
          add(run);
          run = 0;
        }
      }
      if (run) add(run);
    }
  }

  /// Infinity when no path of free cells joins the two (or an end's own cell and bin is blocked,
  /// which a collision-free pose never is).
  double shortest(const htamp::Pose2& from, const htamp::Pose2& to) const {
    const auto cell_of = [&](const htamp::Pose2& q) {
      return std::pair{std::clamp(static_cast<int>((q.x - x0_) / h_), 0, nx_ - 1),
                       std::clamp(static_cast<int>((q.y - y0_) / h_), 0, ny_ - 1)};
    };
    const auto [si, sj] = cell_of(from);
    const auto [gi, gj] = cell_of(to);
    const std::uint64_t start_bit = std::uint64_t{1} << bin_of(from.yaw), goal_bit = std::uint64_t{1} << bin_of(to.yaw);
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (!(masks_[index(si, sj)] & start_bit) || !(masks_[index(gi, gj)] & goal_bit)) return inf;
    const std::size_t cells = masks_.size();
    const auto node_with = [&](int i, int j, std::uint64_t bit) {
      const std::size_t c = index(i, j);
      for (std::uint8_t r = 0; r < count_[c]; ++r)
        if (runs_[c][r] & bit) return 4 * c + r;
      return std::size_t{0};
    };
    const std::size_t start = node_with(si, sj, start_bit), goal = node_with(gi, gj, goal_bit);
    const double gx = gi, gy = gj;
    std::vector<double> dist(4 * cells, inf);
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    dist[start] = 0;
    open.push({std::hypot(si - gx, sj - gy), start});
    static constexpr std::array<std::array<int, 2>, 16> moves{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1},
                                                                {2, 1}, {2, -1}, {-2, 1}, {-2, -1}, {1, 2}, {-1, 2}, {1, -2}, {-1, -2}}};
    while (!open.empty()) {
      const auto [f, node] = open.top();
      open.pop();
      const std::size_t c = node / 4;
      const int i = static_cast<int>(c % static_cast<std::size_t>(nx_)), j = static_cast<int>(c / static_cast<std::size_t>(nx_));
      const double d = dist[node];
      if (f > d + std::hypot(i - gx, j - gy) + 1e-9) continue;  // a stale entry
      if (node == goal) return std::max(std::hypot(to.x - from.x, to.y - from.y), d * h_ / 1.0275 - std::sqrt(2.0) * h_);
      const std::uint64_t here = runs_[c][node % 4];
      for (const auto& mv : moves) {
        const int a = i + mv[0], b = j + mv[1];
        if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
        std::uint64_t via = ~std::uint64_t{0};
        if (std::abs(mv[0]) == 2) via = masks_[index(i + mv[0] / 2, j)] | masks_[index(i + mv[0] / 2, b)];
        if (std::abs(mv[1]) == 2) via = masks_[index(i, j + mv[1] / 2)] | masks_[index(a, j + mv[1] / 2)];
        const std::size_t nc = index(a, b);
        const std::uint64_t shared = here & masks_[nc] & via;
        if (!shared) continue;
        const double nd = d + std::hypot(mv[0], mv[1]);
        for (std::uint8_t r = 0; r < count_[nc]; ++r) {
          if (!(runs_[nc][r] & shared)) continue;
          const std::size_t next = 4 * nc + r;
          if (nd < dist[next]) {
            dist[next] = nd;
            open.push({nd + std::hypot(a - gx, b - gy), next});
          }
        }
      }
    }
    return inf;
  }

 private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i); }
  static double bin_yaw(int k) { return -htamp::pi + (k + 0.5) * 2 * htamp::pi / bins; }
  static int bin_of(double yaw) {
    const double t = (htamp::wrap_angle(yaw) + htamp::pi) / (2 * htamp::pi);
    return std::clamp(static_cast<int>(t * bins), 0, bins - 1);
  }
  double h_, x0_, y0_;
  int nx_ = 0, ny_ = 0;
  std::array<double, bins> cos_{}, sin_{};
  std::vector<std::uint64_t> masks_;  // per cell: the free heading bins
  std::vector<std::array<std::uint64_t, 4>> runs_;  // per cell: its runs of free bins
  std::vector<std::uint8_t> count_;                 // per cell: how many runs
};

/// Planar length of a route (m).
inline double planar_length(const std::vector<htamp::Pose2>& r) {
  double m = 0;
  for (std::size_t i = 1; i < r.size(); ++i) m += std::hypot(r[i].x - r[i - 1].x, r[i].y - r[i - 1].y);
  return m;
}

/// Issue 15's line for a route: at most this many times a lower bound between its ends.
inline constexpr double route_ratio_line = 1.15;

/// What the yardsticks say of one plan.
struct WalkQuality {
  double footsteps = 0, footstep_bound = 0;  ///< the plan's footsteps, and the sum of its routes' bounds
  double route_metres = 0;
  /// The largest route length over each lower bound of its ends (routes > 5 cm): the disc
  /// inscribed in the plan file's walking box, and the body (BodyRouteBound).
  double worst_disc_ratio = 0, worst_body_ratio = 0;
  /// Routes judged (> 5 cm), and how many of them are at most route_ratio_line times each (finite)
  /// bound.
  int routes = 0, routes_within_disc = 0, routes_within_body = 0;
  int walks_after_walks = 0;        ///< walking actions that directly follow another
  double footstep_ratio() const { return footstep_bound > 0 ? footsteps / footstep_bound : 0; }
};

/// The inscribed disc of the plan's walking geometry about the base frame.
inline double inscribed_radius(const htamp::io::WalkingGeometry& g) {
  if (g.radius) return *g.radius;
  if (g.box) return 0.5 * std::min((*g.box)[0], (*g.box)[1]);
  return 0;
}

/// The body bound of a scenario in one world state, built once per process (the grid takes a
/// tenth of a second or so, and the benchmarks judge many plans of each scenario).
inline const BodyRouteBound& body_route_bound(const htamp::io::Scenario& sc, const htamp::io::WorldState& w,
                                              const BodyFootprint& body) {
  static std::map<std::string, std::unique_ptr<BodyRouteBound>> built;
  std::string key = sc.name + " " + std::to_string(body.back) + " " + std::to_string(body.front) + " " +
                    std::to_string(body.half_width);
  for (const auto& [name, on] : w.force_fields) key += " " + name + (on ? "=1" : "=0");
  auto& slot = built[key];
  if (!slot) slot = std::make_unique<BodyRouteBound>(sc, w, body);
  return *slot;
}

inline WalkQuality walk_quality(const htamp::io::Scenario& sc, const htamp::io::Plan& plan,
                                const htamp::walking::FootstepParams& p, const BodyFootprint& body) {
  WalkQuality q;
  q.footsteps = static_cast<double>(plan.footsteps.size());
  const std::vector<htamp::io::WorldState> states = htamp::io::states_along(sc, plan);
  const double r = inscribed_radius(plan.walking_geometry);
  bool previous_walk = false;
  for (std::size_t i = 0; i < plan.actions.size(); ++i) {
    const std::vector<htamp::Pose2>* route = htamp::io::route_of(plan.actions[i]);
    if (route && previous_walk) ++q.walks_after_walks;
    previous_walk = route != nullptr;
    if (!route || route->size() < 2) continue;
    q.footstep_bound += footstep_bound(*route, p, [&](const htamp::Pose2& at) {
      return footprint_fits(sc, states[i], plan.walking_geometry, at);
    });
    const double len = planar_length(*route);
    q.route_metres += len;
    if (len < 0.05) continue;
    const double disc = shortest_disc_route(sc, states[i], r, route->front(), route->back());
    ++q.routes;
    if (disc > 1e-9 && std::isfinite(disc)) q.worst_disc_ratio = std::max(q.worst_disc_ratio, len / disc);
    if (std::isfinite(disc) && len <= route_ratio_line * disc) ++q.routes_within_disc;
    const double lower = body_route_bound(sc, states[i], body).shortest(route->front(), route->back());
    if (lower > 1e-9 && std::isfinite(lower)) q.worst_body_ratio = std::max(q.worst_body_ratio, len / lower);
    if (std::isfinite(lower) && len <= route_ratio_line * lower) ++q.routes_within_body;
  }
  return q;
}

}  // namespace htamp::bench
