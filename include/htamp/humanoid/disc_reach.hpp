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

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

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

}  // namespace htamp::humanoid
