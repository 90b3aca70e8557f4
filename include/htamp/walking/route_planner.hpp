#pragma once
// Route planning (section IV-A): RRT-connect in SE(2) for the walking swept volume, the robot
// treated as holonomic (it can step in any direction), inside the room; routes shortcut and
// re-checked; directly or through the star roadmap. Generic over collision_backend.
//
// Edge resolution: consecutive checked poses along an edge are at most `resolution` apart in the
// SE(2) metric |dxy| + w |dyaw| (w = yaw_weight), i.e. by default <= 0.025 m of translation and
// <= 0.05 rad of yaw (w = 0.5 m/rad). Any pose between two checked ones is within resolution / 2 of
// one of them, and a point of the volume at planar radius r then moves at most
// delta = max(1, r / w) * resolution / 2 (0.015 m for a body box of planar radius r = 0.59 m). The check
// uses the volume grown by delta on every horizontal side, so every pose along every edge, not only
// the checked ones, clears the world with the nominal volume.

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <unordered_map>
#include <utility>
#include <vector>

#include "htamp/collision/concepts.hpp"
#include "htamp/core/angles.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/random.hpp"
#include "htamp/core/status.hpp"
#include "htamp/core/stop.hpp"
#include "htamp/planning/motion_validator.hpp"
#include "htamp/planning/path.hpp"
#include "htamp/planning/roadmap/star_roadmap.hpp"
#include "htamp/planning/rrt/rrt_connect.hpp"
#include "htamp/planning/simplify.hpp"
#include "htamp/planning/spaces/se2_space.hpp"
#include "htamp/walking/footsteps.hpp"
#include "htamp/walking/walking_volume.hpp"

namespace htamp::walking {

/// The room's floor rectangle: the volume must stay inside it.
struct RoomBounds {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
};

struct RouteParams {
  double resolution = 0.025;  ///< SE(2) metric; see the header comment
  double yaw_weight = 0.5;    ///< m/rad
  double range = 0.0;         ///< RRT-connect step; 0: 0.2 * the space's maximum extent
  std::size_t shortcut_attempts = 100;  ///< random shortcuts after waypoint reduction; 0: none
  std::size_t shorten_attempts = 100;   ///< the same, in shorten() (a route walked as it is)
  /// plan_via_star answers with the straight motion between the two poses where it is valid.
  bool star_straight_first = true;
  /// Grow the checked volume by the motion bound delta (header comment); false: check the nominal
  /// volume at the sampled poses only.
  bool cover_edges = true;
  /// The robot's step limits (its FootstepParams' max_forward, max_backward, max_lateral and
  /// max_turn: stance-centre advance per step), for walk_forward, choose_headings and pull_tight; 0: unknown.
  double forward_step = 0, backward_step = 0, lateral_step = 0, turn_step = 0;
  /// The robot's footstep model, where known: pull_tight then also moves the waypoints of walks
  /// that turn as they go, and keeps a result only where plan_footsteps (footprints not checked)
  /// takes no more footsteps than before. A walk that turns while it sidesteps can break a step
  /// limit at the feet, and the footstep planner then takes those steps shorter, in more
  /// footsteps than centre_increments counts.
  std::optional<FootstepParams> footstep_model;
};

/// A route's length in the plane (m), turns on the spot counting nothing.
inline double planar_length(const std::vector<Pose2>& route) {
  double l = 0;
  for (std::size_t k = 1; k < route.size(); ++k) l += std::hypot(route[k].x - route[k - 1].x, route[k].y - route[k - 1].y);
  return l;
}

struct RouteResult {
  Status status = Status::Stopped;  ///< Solved, InvalidStart, InvalidGoal, Stopped, Cancelled or RecheckFailed
  plan::PlanResult rrt;           ///< of the direct RRT-connect call (zeros through the star)
  std::size_t planner_calls = 0; ///< RRT-connect calls (star edges planned, or 1 direct)
  std::size_t shortcuts = 0, removed_vertices = 0;
  std::size_t state_checks = 0;  ///< all volume checks of the call
  double length = 0;             ///< in the SE(2) metric
  double seconds = 0;
  bool solved() const { return status == Status::Solved; }
};

namespace detail_route {
/// What one volume check needs; the planner owns it, checkers point at it.
template <class B>
struct Scene {
  const B* backend = nullptr;
  RoomBounds room;
  collision::Shape body_shape, held_shape;
  Isometry3 base_T_body = Isometry3::Identity(), base_T_held = Isometry3::Identity();
  bool holding = false;
  // Planar corners of each box in the base frame (8 corners projected: any box rotation).
  std::array<Vector2, 8> body_corners{}, held_corners{};
  std::vector<collision::ObjectId> ignore;

  // Every corner is within this of the base origin in the plane (body and held object): a pose
  // this far from each wall needs no corner test.
  double corner_radius = 0;

  static void corners_of(const VolumeShape& s, std::array<Vector2, 8>& out) {
    const Vector3 h = s.box.half_extents();
    for (int i = 0; i < 8; ++i)
      out[static_cast<std::size_t>(i)] =
          (s.base_T_shape * Vector3((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(),
                                    (i & 4 ? 1 : -1) * h.z()))
              .head<2>();
  }
  static double radius_of(const std::array<Vector2, 8>& pts) {
    double r = 0;
    for (const Vector2& q : pts) r = std::max(r, q.norm());
    return r;
  }
  double delta = 0;  // growth of every horizontal side (see the header comment)
  // An upright capsule that holds the volume at every heading about the base (radius
  // corner_radius, its straight part over the boxes' heights), centred `turn_z` above the floor:
  // turns_freely. A capsule, not a cylinder, so that both backends test it against boxes exactly
  // without FCL (and the primitive backend takes cylinders as capsules anyway).
  collision::Shape turn_shape = collision::Capsule{};
  double turn_z = 0;

  void set_volume(const WalkingVolume& v, double resolution, double yaw_weight, bool cover_edges) {
    delta = cover_edges ? std::max(1.0, v.planar_radius() / yaw_weight) * 0.5 * resolution : 0.0;
    VolumeShape body = v.body;  // rotated about z only: grow x and y
    body.box.size += Vector3(2 * delta, 2 * delta, 0);
    body_shape = body.box;
    base_T_body = body.base_T_shape;
    corners_of(body, body_corners);
    corner_radius = radius_of(body_corners);
    holding = v.held.has_value();
    if (holding) {
      VolumeShape held = *v.held;  // any rotation: grow every side
      held.box.size += Vector3::Constant(2 * delta);
      held_shape = held.box;
      base_T_held = held.base_T_shape;
      corners_of(held, held_corners);
      corner_radius = std::max(corner_radius, radius_of(held_corners));
    }
    double z_lo = std::numeric_limits<double>::infinity(), z_hi = -z_lo;
    const auto heights = [&](const VolumeShape& s) {
      const Vector3 h = s.box.half_extents();
      for (int i = 0; i < 8; ++i) {
        const double z = (s.base_T_shape * Vector3((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z())).z();
        z_lo = std::min(z_lo, z), z_hi = std::max(z_hi, z);
      }
    };
    heights(v.body);
    if (v.held) heights(*v.held);
    turn_shape = collision::Capsule{corner_radius, z_hi - z_lo};
    turn_z = 0.5 * (z_lo + z_hi);
  }
  /// The volume turns on the spot at `p` to any heading: the capsule about it is inside the room
  /// and clear (one query instead of one per 0.05 rad of the turn; false says nothing).
  bool turns_freely(const Pose2& p) const {
    const double r = corner_radius;
    if (!(p.x - r > room.x_min && p.x + r < room.x_max && p.y - r > room.y_min && p.y + r < room.y_max)) return false;
    Isometry3 world_T_turn = Isometry3::Identity();
    world_T_turn.translation() << p.x, p.y, turn_z;
    return !backend->shape_hits_world(turn_shape, world_T_turn, std::span<const collision::ObjectId>(ignore));
  }
  bool inside_room(double c, double s, const Pose2& p, const std::array<Vector2, 8>& pts) const {
    for (const Vector2& q : pts) {
      const double x = p.x + c * q.x() - s * q.y(), y = p.y + s * q.x() + c * q.y();
      if (x < room.x_min || x > room.x_max || y < room.y_min || y > room.y_max) return false;
    }
    return true;
  }
  bool valid(const Pose2& p) const {
    const auto [s, c] = sin_cos(p.yaw);
    const double r = corner_radius;  // 1e-9 under: a corner exactly on a wall is tested exactly
    const bool clear_of_walls = p.x - r > room.x_min + 1e-9 && p.x + r < room.x_max - 1e-9 &&
                                p.y - r > room.y_min + 1e-9 && p.y + r < room.y_max - 1e-9;
    if (!clear_of_walls) {
      if (!inside_room(c, s, p, body_corners)) return false;
      if (holding && !inside_room(c, s, p, held_corners)) return false;
    }
    Isometry3 world_T_base;
    world_T_base.linear() << c, -s, 0, s, c, 0, 0, 0, 1;
    world_T_base.translation() << p.x, p.y, 0.0;
    world_T_base.makeAffine();
    const std::span<const collision::ObjectId> ign(ignore);
    if (backend->shape_hits_world(body_shape, world_T_base * base_T_body, ign)) return false;
    return !(holding && backend->shape_hits_world(held_shape, world_T_base * base_T_held, ign));
  }
};

template <class B>
struct Checker {
  const Scene<B>* scene;
  bool operator()(const Pose2& p) const { return scene->valid(p); }
};
}  // namespace detail_route

/// The route planner: space, validator and RRT-connect buffers, reused between calls, so that
/// direct queries do not allocate once the buffers have grown to the problem. The backend is held
/// by reference: when its world changes, call clear_roadmap() (the star's edges are stale).
/// Movable, not copyable. One planner per thread.
template <collision::collision_backend B>
class RoutePlanner {
  using Scene = detail_route::Scene<B>;
  using Checker = detail_route::Checker<B>;
  using Validator = plan::DiscreteMotionValidator<plan::SE2Space, Checker>;
  using Rrt = plan::RrtConnect<plan::SE2Space, Validator>;
  using Star = plan::StarRoadmap<plan::SE2Space, Rrt, Validator>;

  struct Impl {
    Scene scene;
    plan::SE2Space space;
    Validator validator;
    Rrt rrt;
    typename Rrt::Data data;
    std::optional<Star> star;
    std::vector<Pose2> path;
    std::vector<double> cum;
    std::vector<Pose2> walked, pieces;  // walk_forward's scratch
    // turn_points' straight steps back from a waypoint (15, 30, 45 cm): unknown (-1), blocked (0)
    // or clear (1), kept for one walk_forward call, which asks of each waypoint many times.
    std::vector<std::pair<Pose2, std::array<signed char, 3>>> steps_back;

    Impl(const B& backend, const WalkingVolume& volume, const RoomBounds& room, const RouteParams& p)
        : space(room.x_min, room.x_max, room.y_min, room.y_max, p.yaw_weight),
          validator(space, Checker{&scene}, p.resolution),
          rrt(space, validator, plan::RrtConnectParams{p.range}),
          data(space) {
      scene.backend = &backend;
      scene.room = room;
      scene.set_volume(volume, p.resolution, p.yaw_weight, p.cover_edges);
    }
  };

 public:
  RoutePlanner(const B& backend, const WalkingVolume& volume, const RoomBounds& room,
               const RouteParams& params = {})
      : params_(params), impl_(std::make_unique<Impl>(backend, volume, room, params)) {}

  /// A new volume (e.g. with_held_object / without_held_object): the star is cleared.
  void set_volume(const WalkingVolume& volume) {
    impl_->scene.set_volume(volume, params_.resolution, params_.yaw_weight, params_.cover_edges);
    clear_roadmap();
  }
  /// World objects the volume may overlap (e.g. the held object's own world entry): the star is
  /// cleared.
  void set_ignore(std::span<const collision::ObjectId> ignore) {
    impl_->scene.ignore.assign(ignore.begin(), ignore.end());
    clear_roadmap();
  }
  /// Forgets the star roadmap's edges (call after the world changed).
  void clear_roadmap() { impl_->star.reset(); }

  /// The volume at `p` (grown by edge_margin()) is inside the room and clear of the world.
  bool is_valid(const Pose2& p) const { return impl_->scene.valid(p); }
  /// The volume turns on the spot at `p` to every heading, as one query tells: the capsule about
  /// the base that holds it at any heading is inside the room and clear. False says only that the
  /// capsule is not (the turn may still fit).
  bool turns_freely(const Pose2& p) const { return impl_->scene.turns_freely(p); }
  /// Every edge of `route` passes the edge check at the planner's resolution.
  bool check_route(const std::vector<Pose2>& route) {
    if (route.empty() || !is_valid(route.front())) return false;
    for (std::size_t k = 1; k < route.size(); ++k)
      if (!motion_valid(route[k - 1], route[k])) return false;
    return true;
  }

  /// The nearest pose, straight behind `at` or to either side of it at its heading and at most
  /// `reach` metres away, where the volume can turn on the spot (it stands at every eighth of a
  /// turn), with the straight motion there passing the edge check: `at` itself when it can turn
  /// where it stands; nullopt when there is none. A stance in a gap that the volume fits only
  /// facing one way (between a table and a wall) is left this way, and walked from there facing
  /// along the route: an arc out of the gap that turns as it goes is walked sideways, and turns
  /// back.
  std::optional<Pose2> turning_room(const Pose2& at, double reach) {
    constexpr double step = 0.05;  // m between the poses tried
    const auto turns = [&](const Pose2& q) {
      if (turns_freely(q)) return true;
      for (int k = 0; k < 8; ++k)
        if (!is_valid(Pose2{q.x, q.y, wrap_angle(q.yaw + k * 0.25 * pi)})) return false;
      return true;
    };
    if (turns(at)) return at;
    const double c = std::cos(at.yaw), s = std::sin(at.yaw);
    // Back, left, right: unit directions in the world.
    const std::array<std::array<double, 2>, 3> dirs{{{-c, -s}, {-s, c}, {s, -c}}};
    std::array<bool, 3> blocked{};
    for (double d = step; d <= reach + 1e-9; d += step)
      for (std::size_t k = 0; k < dirs.size(); ++k) {
        if (blocked[k]) continue;
        const Pose2 q{at.x + d * dirs[k][0], at.y + d * dirs[k][1], at.yaw};
        if (!is_valid(q)) {
          blocked[k] = true;
          continue;
        }
        if (turns(q) && motion_valid(at, q)) return q;
      }
    return std::nullopt;
  }

  const plan::SE2Space& space() const { return impl_->space; }
  const RouteParams& params() const { return params_; }
  /// While on, the edge checks of walk_forward, pull_tight, round_corners and turning_room are
  /// kept and answered again without a collision query: the walks of one end-to-end route in one
  /// world ask for many of the same motions (HumanoidGeometry::reroute, which walks one path
  /// forward again with several weights on length). Off forgets them; turn it off before the
  /// world or the volume changes.
  void remember_motions(bool on) {
    remember_motions_ = on;
    if (!on) motions_.clear();
  }
  double resolution() const { return params_.resolution; }
  /// How much the checked volume is grown on each horizontal side [m].
  double edge_margin() const { return impl_->scene.delta; }
  /// Configurations the star roadmap holds (0 when it has none).
  std::size_t roadmap_size() const { return impl_->star ? impl_->star->size() : 0; }

  /// Plans from -> to with RRT-connect, then waypoint reduction and shortcuts, then re-checks
  /// every edge. On success `route` holds from, ..., to.
  RouteResult plan(const Pose2& from, const Pose2& to, const StopCondition& stop, Rng& rng,
                  std::vector<Pose2>& route) {
    Impl& m = *impl_;
    const auto t0 = Clock::now();
    const std::size_t checks0 = m.validator.checks();
    RouteResult st;
    route.clear();
    st.rrt = m.rrt.solve(from, to, stop, rng, m.data, m.path);
    st.planner_calls = 1;
    st.status = st.rrt.status;
    if (st.solved()) finish(st, rng, stop);
    if (st.solved()) route.assign(m.path.begin(), m.path.end());
    st.state_checks = m.validator.checks() - checks0;
    st.seconds = seconds_since(t0);
    return st;
  }

  /// Plans from -> to through the star roadmap centred at `center` (e.g. the start configuration):
  /// the straight motion where it is valid (RouteParams::star_straight_first); else the edges
  /// center -> from and center -> to are planned on first use and kept, and the chained path is
  /// reduced, shortcut and re-checked. A different centre starts a new star.
  RouteResult plan_via_star(const Pose2& center, const Pose2& from, const Pose2& to,
                           const StopCondition& stop, Rng& rng, std::vector<Pose2>& route) {
    Impl& m = *impl_;
    const auto t0 = Clock::now();
    const std::size_t checks0 = m.validator.checks();
    RouteResult st;
    route.clear();
    if (!m.star || !(m.star->center() == center)) m.star.emplace(m.space, m.rrt, m.validator, center);
    const std::size_t calls0 = m.star->stats().planner_calls;
    const auto done = [&](Status s) {
      st.status = s;
      st.planner_calls = m.star->stats().planner_calls - calls0;
      st.state_checks = m.validator.checks() - checks0;
      st.seconds = seconds_since(t0);
      return st;
    };
    if (!is_valid(from)) return done(Status::InvalidStart);
    if (!is_valid(to)) return done(Status::InvalidGoal);
    m.path.clear();
    if (m.space.distance(from, to) == 0) {
      m.path.push_back(from);
    } else if (params_.star_straight_first && motion_valid(from, to)) {
      // The straight walk, where it is free, is what the star's chain would be shortened to at
      // best: no edges through the centre to plan, join, reduce and shortcut.
      m.path = {from, to};
      st.status = Status::Solved;
      st.length = m.space.distance(from, to);
      route.assign(m.path.begin(), m.path.end());
      return done(st.status);
    } else {
      const std::vector<Pose2>* e1 = m.star->edge_to(from, stop, rng);
      if (!e1) return done(stop.stopped_status());
      m.path.assign(e1->rbegin(), e1->rend());  // from -> center
      const std::vector<Pose2>* e2 = m.star->edge_to(to, stop, rng);
      if (!e2) return done(stop.stopped_status());
      m.path.insert(m.path.end(), e2->begin() + 1, e2->end());
    }
    st.status = Status::Solved;
    finish(st, rng, stop);
    if (st.solved()) route.assign(m.path.begin(), m.path.end());
    return done(st.status);
  }

  /// Rewrites a route that passes the edge check so that the robot walks it as a humanoid walks:
  /// each segment facing along it or straight away from it (turn, walk, turn back to the route's
  /// heading) where that takes fewer steps than the segment as planned (centre increments within
  /// the step limits, as walking/footsteps.hpp takes them) and every new edge passes the check.
  /// Where the volume cannot turn at a segment's end (a stance at a table), the turn is made a
  /// little along the segment (5, 10, 20, ... cm) or after stepping back from that end along its
  /// own heading (15, 30, 45 cm), whichever the check allows and costs fewer steps (turn_points);
  /// consecutive turns on one spot become one, and a waypoint that a valid motion of no more steps
  /// skips goes. So the robot sidesteps only where a passage is narrower than it is wide or where
  /// the segment is a step or two. With a `length_weight` (steps per metre), each choice costs
  /// its steps plus that weight times its length, so that a shorter walk is taken where it costs
  /// few more steps (HumanoidGeometry::keep_short). Returns the steps saved; 0 and `route` as it
  /// was without step limits (RouteParams) or when the route does not pass the check.
  double walk_forward(std::vector<Pose2>& route, double length_weight = 0) {
    Impl& m = *impl_;
    const RouteParams& p = params_;
    if (!has_step_limits() || route.size() < 2 || !check_route(route)) return 0;
    m.steps_back.clear();
    // A long segment that turns as it goes is walked partly sideways, and where the volume cannot
    // turn near its ends (a doorway, a table) no facing walk replaces it whole: it is cut into
    // pieces of at most `piece` metres at poses on it (already checked), so that the walk can
    // turn part of the way along.
    constexpr double piece = 0.5;
    std::vector<Pose2>& points = m.pieces;
    points.assign(1, route.front());
    for (std::size_t k = 1; k < route.size(); ++k) {
      const Pose2& a = route[k - 1];
      const Pose2& b = route[k];
      const double d = std::hypot(b.x - a.x, b.y - a.y);
      const double planned = steps(a, b);
      const int cuts = planned > d / p.forward_step + 2 ? static_cast<int>(std::ceil(d / piece)) : 1;
      for (int c = 1; c < cuts; ++c) {
        Pose2 q;
        m.space.interpolate(a, b, static_cast<double>(c) / cuts, q);
        points.push_back(q);
      }
      points.push_back(b);
    }
    // Shortest walk in steps over those waypoints (dynamic programming): from waypoint i to
    // waypoint j either as planned (j = i + 1) or facing along the straight line i -> j, for j up
    // to i + max_skip (a run of short sidesteps along a table becomes one walk).
    constexpr std::size_t max_skip = 6;
    const double before = route_steps(route) + length_weight * planar_length(route);
    const std::size_t n = points.size();
    std::vector<double> cost(n, std::numeric_limits<double>::infinity());
    std::vector<std::size_t> from(n, 0);
    std::vector<std::array<Pose2, 4>> via(n);  // per waypoint j: the facing walk that reaches it, if taken
    std::vector<char> facing(n, 0);
    cost[0] = 0;
    for (std::size_t j = 1; j < n; ++j) {
      const double planned = steps(points[j - 1], points[j]) +
                             length_weight * std::hypot(points[j].x - points[j - 1].x, points[j].y - points[j - 1].y);
      cost[j] = cost[j - 1] + planned;
      from[j] = j - 1;
      for (std::size_t i = j - 1; i + max_skip >= j; --i) {
        std::array<Pose2, 4> w{};
        const double c = facing_walk(points[i], points[j], j > i + 1, cost[j] - cost[i], length_weight, w);
        if (cost[i] + c < cost[j]) {
          cost[j] = cost[i] + c;
          from[j] = i;
          via[j] = w;
          facing[j] = 1;
        }
        if (i == 0) break;
      }
    }
    std::vector<std::size_t> chain;
    for (std::size_t j = n - 1; j > 0; j = from[j]) chain.push_back(j);
    std::vector<Pose2>& out = m.walked;
    out.assign(1, route.front());
    const auto push = [&](const Pose2& q) {
      if (steps(out.back(), q) > 0) out.push_back(q);
    };
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      if (facing[*it])
        for (const Pose2& q : via[*it]) push(q);
      push(points[*it]);
    }
    // Consecutive poses on one spot (a turn back and the next walk's turn): one turn, where it is
    // no more steps and the volume can make it.
    std::size_t w = 0;
    for (std::size_t r = 0; r < out.size();) {
      std::size_t e = r;
      double apart = 0;
      while (e + 1 < out.size() && std::hypot(out[e + 1].x - out[r].x, out[e + 1].y - out[r].y) < 1e-9)
        apart += steps(out[e], out[e + 1]), ++e;
      out[w++] = out[r];
      const bool one_turn = e >= r + 2 && steps(out[r], out[e]) <= apart && motion_valid(out[r], out[e]);
      for (std::size_t k = one_turn ? e : r + 1; k <= e; ++k) out[w++] = out[k];
      r = e + 1;
    }
    out.resize(w);
    // A waypoint whose neighbours a valid motion of no more steps joins goes: a step out and back
    // where the walk before it already turned, a turn split in two.
    for (std::size_t k = 1; k + 1 < out.size();) {
      if (steps(out[k - 1], out[k + 1]) <= steps(out[k - 1], out[k]) + steps(out[k], out[k + 1]) &&
          motion_valid(out[k - 1], out[k + 1])) {
        out.erase(out.begin() + static_cast<std::ptrdiff_t>(k));
        if (k > 1) --k;
      } else {
        ++k;
      }
    }
    double after = length_weight * planar_length(out);
    for (std::size_t k = 1; k < out.size(); ++k) after += steps(out[k - 1], out[k]);
    const double steps_before = route_steps(route);
    if (after < before && check_route(out)) route.assign(out.begin(), out.end());
    choose_headings(route);
    return steps_before - route_steps(route);
  }

  /// Pulls a walked route's corners in. Each waypoint between two walks that face along
  /// themselves (or straight away) moves toward the straight line between its neighbours (all the
  /// way, half, a quarter, ...) or halfway toward either neighbour (or a half, a quarter of that):
  /// the first of those moves that shortens the route, takes no more steps before rounding, and
  /// whose changed motions all pass the edge check. The walks turn with it, and so do the turns on
  /// the spot at their ends. Faced walks longer than 0.3 m are split first, so a walk round a
  /// corner bends as a polygon. Then, as each motion's steps are rounded up on their own, a
  /// waypoint moves 1 to 4 cm where that saves a whole step, and one goes where a single walk
  /// between its neighbours takes fewer steps. A walk that turns as it goes (not faced) keeps its
  /// headings; its waypoints move only with RouteParams::footstep_model, and the footstep
  /// planner's count must then not grow. Why: walk_forward turns only at RRT-connect's waypoints
  /// and at poses on its segments, so a walk round a table's corner went out square (an L) and
  /// came back, and a stance that could not turn stepped straight back past where the next walk
  /// returns. With the footstep model, a small turn on the spot is also made while walking into
  /// or out of its station where that takes fewer steps. Returns the steps saved (route_steps);
  /// `route` is left as it was (0) without step limits, when a waypoint holds more than one turn,
  /// or unless the result is shorter in no more steps or takes fewer and is no longer.
  double pull_tight(std::vector<Pose2>& route) {
    Impl& m = *impl_;
    if (!has_step_limits() || route.size() < 3) return 0;
    // Stations: the route's distinct positions, arrived at with heading `in`, left with `out`.
    struct Station {
      double x, y, in, out;
    };
    std::vector<Station> st;
    for (std::size_t k = 0; k < route.size(); ++k) {
      const Pose2& q = route[k];
      if (!st.empty() && std::hypot(q.x - st.back().x, q.y - st.back().y) < 1e-9) {
        if (k >= 2 && std::hypot(route[k - 2].x - q.x, route[k - 2].y - q.y) < 1e-9) return 0;  // two turns on a spot
        st.back().out = q.yaw;
      } else {
        st.push_back({q.x, q.y, q.yaw, q.yaw});
      }
    }
    // Segments that are not faced are changed only where the result's footsteps are counted.
    const bool counted = params_.footstep_model.has_value();
    // Per segment (station k - 1 -> k): faced along it (0 no, 1 forward, -1 backward).
    std::vector<int> faced;
    const auto facing = [](const Station& a, const Station& b) {
      return facing_sense(Pose2{a.x, a.y, a.out}, Pose2{b.x, b.y, b.in});
    };
    // A faced walk longer than `split` gets stations along it, which may then bend it (a walk
    // round a corner as a polygon, not one square turn).
    constexpr double split = 0.3;
    {
      std::vector<Station> all{st.front()};
      faced.assign(1, 0);
      for (std::size_t k = 1; k < st.size(); ++k) {
        const Station &a = st[k - 1], &b = st[k];
        const int f = facing(a, b);
        const double d = std::hypot(b.x - a.x, b.y - a.y);
        const int pieces = f ? static_cast<int>(std::ceil(d / split)) : 1;
        for (int c = 1; c < pieces; ++c) {
          const double t = static_cast<double>(c) / pieces;
          all.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.out, a.out});
          faced.push_back(f);
        }
        all.push_back(b);
        faced.push_back(f);
      }
      st.swap(all);
    }
    const std::size_t n = st.size();
    if (n < 3) return 0;
    const auto pose_in = [](const Station& s) { return Pose2{s.x, s.y, s.in}; };
    const auto pose_out = [](const Station& s) { return Pose2{s.x, s.y, s.out}; };
    // Steps (by `cost`: real_steps or steps) and the motions to check of station k's turn, the
    // segments on either side of it and its neighbours' turns.
    const auto window = [&](const std::vector<Station>& s, std::size_t k, auto cost) {
      return cost(pose_in(s[k - 1]), pose_out(s[k - 1])) + cost(pose_out(s[k - 1]), pose_in(s[k])) +
             cost(pose_in(s[k]), pose_out(s[k])) + cost(pose_out(s[k]), pose_in(s[k + 1])) +
             cost(pose_in(s[k + 1]), pose_out(s[k + 1]));
    };
    const auto local_steps = [&](const std::vector<Station>& s, std::size_t k) {
      return window(s, k, [&](const Pose2& a, const Pose2& b) { return real_steps(a, b); });
    };
    const auto whole_steps = [&](const std::vector<Station>& s, std::size_t k) {
      return window(s, k, [&](const Pose2& a, const Pose2& b) { return steps(a, b); });
    };
    const auto local_valid = [&](const std::vector<Station>& s, std::size_t k) {
      return motion_valid(pose_in(s[k - 1]), pose_out(s[k - 1])) &&
             motion_valid(pose_out(s[k - 1]), pose_in(s[k])) &&
             motion_valid(pose_in(s[k]), pose_out(s[k])) &&
             motion_valid(pose_out(s[k]), pose_in(s[k + 1])) &&
             motion_valid(pose_in(s[k + 1]), pose_out(s[k + 1]));
    };
    const auto local_length = [&](const std::vector<Station>& s, std::size_t k) {
      return std::hypot(s[k].x - s[k - 1].x, s[k].y - s[k - 1].y) + std::hypot(s[k + 1].x - s[k].x, s[k + 1].y - s[k].y);
    };
    // Station k moved to (x, y): the faced segments turn with it.
    std::vector<Station> trial;
    const auto moved = [&](std::size_t k, double x, double y) {
      trial = st;
      trial[k].x = x, trial[k].y = y;
      for (const std::size_t seg : {k, k + 1}) {
        if (!faced[seg]) continue;
        Station &a = trial[seg - 1], &b = trial[seg];
        const double h = wrap_angle(std::atan2(b.y - a.y, b.x - a.x) + (faced[seg] < 0 ? pi : 0.0));
        a.out = h, b.in = h;
      }
    };
    double pulled = 0;  // metres, by the moves toward the line
    constexpr int rounds = 8;
    constexpr double min_move = 0.01;  // m: a move shorter than this is not tried
    for (int round = 0; round < rounds; ++round) {
      bool improved = false;
      for (std::size_t k = 1; k + 1 < n; ++k) {
        if (!counted && (!faced[k] || !faced[k + 1])) continue;
        // The nearest point of the straight line between the neighbours.
        const double ax = st[k - 1].x, ay = st[k - 1].y, bx = st[k + 1].x, by = st[k + 1].y;
        const double dx = bx - ax, dy = by - ay, dd = dx * dx + dy * dy;
        const double t = dd > 0 ? std::clamp(((st[k].x - ax) * dx + (st[k].y - ay) * dy) / dd, 0.0, 1.0) : 0.0;
        // Toward it, or along either of the station's walks (a stance stepped straight back from
        // a table until it could turn, where the next walk comes back past it).
        const std::array<std::array<double, 2>, 3> toward{{{ax + t * dx - st[k].x, ay + t * dy - st[k].y},
                                                          {0.5 * (ax - st[k].x), 0.5 * (ay - st[k].y)},
                                                          {0.5 * (bx - st[k].x), 0.5 * (by - st[k].y)}}};
        const double steps0 = local_steps(st, k), length0 = local_length(st, k);
        bool moved_k = false;
        for (const auto& [qx, qy] : toward) {
          for (double f = 1.0; !moved_k && f * std::hypot(qx, qy) >= min_move; f *= 0.5) {
            const double x = st[k].x + f * qx, y = st[k].y + f * qy;
            if (std::hypot(x - ax, y - ay) < min_move || std::hypot(x - bx, y - by) < min_move) continue;
            moved(k, x, y);
            const double length1 = local_length(trial, k);
            if (!(local_steps(trial, k) <= steps0 + 1e-9 && length1 < length0 - 1e-4)) continue;
            if (!local_valid(trial, k)) continue;
            pulled += length0 - length1;
            st.swap(trial);
            moved_k = improved = true;
          }
          if (moved_k) break;
        }
      }
      if (!improved) break;
    }
    // The pieces' steps are rounded up one by one, so a station that bends its walk a little costs
    // a whole step to turn. First a station moves a centimetre or few where that saves a whole
    // step; then a station goes where the walk straight between its neighbours, faced as both of
    // its walks were, takes fewer steps.
    for (int round = 0; round < 3 && pulled > 0; ++round) {
      bool improved = false;
      for (std::size_t k = 1; k + 1 < n; ++k) {
        if (!counted && (!faced[k] || !faced[k + 1])) continue;
        const double steps0 = whole_steps(st, k);
        bool moved_k = false;
        for (const double r : {0.01, 0.02, 0.04}) {
          for (int d = 0; d < 8 && !moved_k; ++d) {
            const double x = st[k].x + r * std::cos(d * 0.25 * pi), y = st[k].y + r * std::sin(d * 0.25 * pi);
            if (std::hypot(x - st[k - 1].x, y - st[k - 1].y) < min_move || std::hypot(x - st[k + 1].x, y - st[k + 1].y) < min_move)
              continue;
            moved(k, x, y);
            if (whole_steps(trial, k) < steps0 && local_valid(trial, k)) {
              pulled += local_length(st, k) - local_length(trial, k);
              st.swap(trial);
              moved_k = improved = true;
            }
          }
          if (moved_k) break;
        }
      }
      if (!improved) break;
    }
    // A small turn on the spot made while walking instead, into the station or out of it (a walk
    // that turns as it goes, so only where its footsteps are counted).
    for (std::size_t k = 1; counted && k + 1 < n; ++k) {
      if (std::abs(angle_difference(st[k].in, st[k].out)) < 1e-9) continue;
      const double steps0 = whole_steps(st, k);
      for (const bool into : {true, false}) {
        trial = st;
        if (into) trial[k].in = trial[k].out;
        else trial[k].out = trial[k].in;
        if (whole_steps(trial, k) < steps0 && local_valid(trial, k)) {
          faced[into ? k : k + 1] = 0;
          st.swap(trial);
          break;
        }
      }
    }
    for (std::size_t k = 1; k + 1 < st.size();) {
      const Station &a = st[k - 1], &c = st[k + 1];
      const double before = whole_steps(st, k);
      const int f = faced[k] == faced[k + 1] ? faced[k] : 0;
      if (!f && !counted) {
        ++k;
        continue;
      }
      Station a2 = a, c2 = c;
      if (f) {
        const double h = wrap_angle(std::atan2(c.y - a.y, c.x - a.x) + (f < 0 ? pi : 0.0));
        a2.out = h, c2.in = h;
      }
      const double after = steps(pose_in(a2), pose_out(a2)) + steps(pose_out(a2), pose_in(c2)) + steps(pose_in(c2), pose_out(c2));
      if (after < before && motion_valid(pose_in(a2), pose_out(a2)) &&
          motion_valid(pose_out(a2), pose_in(c2)) && motion_valid(pose_in(c2), pose_out(c2))) {
        st[k - 1] = a2, st[k + 1] = c2;
        st.erase(st.begin() + static_cast<std::ptrdiff_t>(k));
        faced.erase(faced.begin() + static_cast<std::ptrdiff_t>(k));
        faced[k] = f;
        if (k > 1) --k;
      } else {
        ++k;
      }
    }
    const std::size_t left = st.size();
    std::vector<Pose2>& out = m.walked;
    out.clear();
    for (std::size_t k = 0; k < left; ++k) {
      const Station& s = st[k];
      // A station between two walks faced the same way that does not turn does not bend either: it goes.
      if (k > 0 && k + 1 < left && faced[k] && faced[k] == faced[k + 1] && std::abs(angle_difference(s.in, s.out)) < 1e-9)
        continue;
      out.push_back(pose_in(s));
      if (std::abs(angle_difference(s.in, s.out)) > 1e-9) out.push_back(pose_out(s));
    }
    out.front() = route.front();
    out.back() = route.back();
    const double length0 = planar_length(route), length1 = planar_length(out);
    // Kept where shorter in no more increments (each motion's rounded up on its own), or in fewer
    // and no longer, and then in no more footsteps.
    const double steps_before = route_steps(route), steps_after = route_steps(out);
    const bool shorter = length1 < length0 - 1e-4 && steps_after <= steps_before;
    if (!shorter && !(steps_after < steps_before && length1 <= length0 + 1e-9)) return 0;
    if (counted) {
      const auto all_clear = [](Foot, const Pose2&) { return true; };
      const FootstepResult now = plan_footsteps(out, *params_.footstep_model, all_clear);
      const FootstepResult was = plan_footsteps(route, *params_.footstep_model, all_clear);
      if (!now.ok() || (was.ok() && now.steps.size() > was.steps.size())) return 0;
    }
    if (!check_route(out)) return 0;
    route.assign(out.begin(), out.end());
    return steps_before - steps_after;
  }

  /// Walks round a route's corners instead of stopping at them to turn. Where a walk facing along
  /// itself (or straight away from it) ends in a turn on the spot and the next walk faces the same
  /// way along itself at the new heading, the corner is cut by a circular arc tangent to both
  /// walks, walked in equal chords of one centre increment each that turn as they go (as
  /// centre_increments counts a chord: at most turn_step of turn, forward_step or backward_step
  /// along the heading and lateral_step across it, the heading swinging by half the chord's turn
  /// either side of the chord). The turn's steps are then taken while walking: a quarter turn,
  /// 8 steps on the spot, walked on an arc of 0.6 m radius, also covers the 0.6 m of each walk
  /// nearest the corner, 8 steps of walking. Radii of 1.2, 0.9, 0.6, 0.45, 0.3 and 0.15 m are
  /// tried, up to what the two walks' lengths allow; of those that take fewer increments the one
  /// that saves most (the larger on a tie) whose chords pass the edge check is kept, with
  /// RouteParams::footstep_model only where plan_footsteps (footprints not checked) then takes
  /// fewer footsteps. Turns of more than 150 degrees stay on the spot. Returns the increments
  /// saved; 0 and `route` as it was without step limits.
  double round_corners(std::vector<Pose2>& route) {
    if (!has_step_limits() || route.size() < 4) return 0;
    const double before = route_steps(route);
    const auto all_clear = [](Foot, const Pose2&) { return true; };
    // The route's footsteps as it stands (with the footstep model), for the next corner's trial.
    std::optional<FootstepResult> footsteps;
    if (params_.footstep_model) footsteps = plan_footsteps(route, *params_.footstep_model, all_clear);
    std::vector<Pose2> arc, trial;
    for (std::size_t k = 1; k + 2 < route.size(); ++k) {
      const Pose2 &in = route[k - 1], &corner = route[k], &turned = route[k + 1], &out = route[k + 2];
      const int sense = facing_sense(in, corner);
      if (sense == 0 || facing_sense(turned, out) != sense || std::hypot(turned.x - corner.x, turned.y - corner.y) > 1e-9)
        continue;
      const double turn = angle_difference(corner.yaw, turned.yaw);
      if (std::abs(turn) < 1e-6 || std::abs(turn) > 150.0 * pi / 180.0) continue;
      const Vector2 u1 = Vector2(corner.x - in.x, corner.y - in.y).normalized();
      const Vector2 u2 = Vector2(out.x - turned.x, out.y - turned.y).normalized();
      const double leg1 = std::hypot(corner.x - in.x, corner.y - in.y), leg2 = std::hypot(out.x - turned.x, out.y - turned.y);
      const double old_steps = steps(in, corner) + steps(corner, turned) + steps(turned, out);
      const double tangent = std::tan(0.5 * std::abs(turn));  // tangent length per metre of radius
      double best_saving = 0;
      bool best_to_out = false;
      std::vector<Pose2> best_arc;
      for (const double radius : {1.2, 0.9, 0.6, 0.45, 0.3, 0.15}) {
        const double t = std::min({radius * tangent, leg1, leg2});
        const double r = t / tangent;  // the largest radius up to `radius` that the walks allow
        if (r < 0.1) continue;
        const Vector2 p(corner.x, corner.y), a = p - t * u1;
        const Vector2 normal = turn > 0 ? Vector2(-u1.y(), u1.x()) : Vector2(u1.y(), -u1.x());
        const Vector2 centre = a + r * normal;
        // Chords of one increment each.
        const auto at = [&](double s) {
          const double c = std::cos(s * turn), sn = std::sin(s * turn);
          const Vector2 v = a - centre;
          return Pose2{centre.x() + c * v.x() - sn * v.y(), centre.y() + sn * v.x() + c * v.y(), wrap_angle(corner.yaw + s * turn)};
        };
        int chords = std::max(1, static_cast<int>(std::ceil(std::abs(turn) / params_.turn_step - 1e-9)));
        while (chords < 64 && real_steps(at(0.0), at(1.0 / chords)) > 1.0 + 1e-9) ++chords;
        arc.clear();
        if (t < leg1 - 1e-9) arc.push_back(at(0.0));
        for (int c = 1; c <= chords; ++c) arc.push_back(at(static_cast<double>(c) / chords));
        // The arc ends on the second walk, or at its end when the walk is no longer than the
        // arc's tangent (then exactly there, not a round-off away from it).
        const bool to_out = t >= leg2 - 1e-9;
        arc.back() = to_out ? out : Pose2{arc.back().x, arc.back().y, turned.yaw};
        double new_steps = steps(in, arc.front());
        for (std::size_t c = 1; c < arc.size(); ++c) new_steps += steps(arc[c - 1], arc[c]);
        if (!to_out) new_steps += steps(arc.back(), out);
        const double saving = old_steps - new_steps;
        if (!(saving > best_saving)) continue;
        bool valid = motion_valid(in, arc.front());
        for (std::size_t c = 1; c < arc.size() && valid; ++c) valid = motion_valid(arc[c - 1], arc[c]);
        if (!valid || (!to_out && !motion_valid(arc.back(), out))) continue;
        best_saving = saving;
        best_arc = arc;
        best_to_out = to_out;
      }
      if (best_arc.empty()) continue;
      trial.assign(route.begin(), route.begin() + static_cast<std::ptrdiff_t>(k));
      trial.insert(trial.end(), best_arc.begin(), best_arc.end());
      trial.insert(trial.end(), route.begin() + static_cast<std::ptrdiff_t>(k + (best_to_out ? 3 : 2)), route.end());
      if (footsteps) {
        FootstepResult now = plan_footsteps(trial, *params_.footstep_model, all_clear);
        if (!now.ok() || (footsteps->ok() && now.steps.size() >= footsteps->steps.size())) continue;
        footsteps = std::move(now);
      }
      route.swap(trial);
      k += best_arc.size() - (best_to_out ? 2 : 1);  // on to the walk after the arc (or its end)
    }
    return before - route_steps(route);
  }

  /// Keeps where a route's waypoints are and chooses the heading the robot has at each interior
  /// one, arriving and leaving (a turn on the spot between them): its planned heading, or facing
  /// along the segment before or after it or halfway between the two, or straight away from any of
  /// those, whichever walk takes the fewest steps and passes the edge check. A route's headings come from RRT-connect's random
  /// samples through the shortcuts: walk_forward replaces a segment by a facing walk only where
  /// the straight line fits, so an arc round a table's corner kept them, and a robot then turned
  /// 140 degrees one way and back while going round it. Shortest path over the candidates
  /// (Viterbi) with the edges checked lazily: only those of the best walk so far, an invalid one
  /// struck out and the walk found again, so the planned headings (valid) bound the answer.
  /// Returns the steps saved; 0 and `route` as it was without step limits or when it does not
  /// pass the check.
  double choose_headings(std::vector<Pose2>& route) {
    Impl& m = *impl_;
    if (!has_step_limits() || route.size() < 3 || !check_route(route)) return 0;
    const std::size_t n = route.size();
    // Layers: the start; each interior waypoint twice (arriving, leaving); the end. Candidate 0 of
    // every layer is the planned heading.
    constexpr std::size_t K = 7;
    const std::size_t layers = 2 * (n - 2) + 2;
    std::vector<std::array<double, K>> yaw(layers);
    std::vector<std::size_t> count(layers, 1), at(layers);
    for (std::size_t l = 0; l < layers; ++l) at[l] = l == 0 ? 0 : l + 1 == layers ? n - 1 : (l + 1) / 2;
    for (std::size_t l = 0; l < layers; ++l) {
      const Pose2& q = route[at[l]];
      yaw[l][0] = q.yaw;
      if (l == 0 || l + 1 == layers) continue;  // the ends keep their headings
      const Pose2& prev = route[at[l] - 1];
      const Pose2& next = route[at[l] + 1];
      std::array<double, 3> headings{};
      std::size_t nh = 0;
      for (const Pose2* e : {&prev, &next}) {
        if (std::hypot(q.x - e->x, q.y - e->y) < 1e-9) continue;  // a turn on the spot: no direction
        headings[nh++] = e == &prev ? std::atan2(q.y - prev.y, q.x - prev.x) : std::atan2(next.y - q.y, next.x - q.x);
      }
      if (nh == 2) headings[nh++] = wrap_angle(headings[0] + 0.5 * angle_difference(headings[0], headings[1]));
      for (std::size_t hi = 0; hi < nh; ++hi) {
        const double h = headings[hi];
        for (const double c : {h, wrap_angle(h + pi)}) {
          bool fresh = true;
          for (std::size_t i = 0; i < count[l]; ++i) fresh = fresh && std::abs(angle_difference(yaw[l][i], c)) > 1e-6;
          if (fresh) yaw[l][count[l]++] = c;
        }
      }
    }
    const auto pose = [&](std::size_t l, std::size_t c) { return Pose2{route[at[l]].x, route[at[l]].y, yaw[l][c]}; };
    // Edge (l, a) -> (l + 1, b): 0 unknown, 1 valid, 2 invalid.
    std::vector<std::array<std::array<char, K>, K>> known(layers);
    for (auto& e : known)
      for (auto& row : e) row.fill(0);
    for (std::size_t l = 0; l + 1 < layers; ++l) known[l][0][0] = 1;  // the planned route passes the check
    std::vector<std::array<double, K>> cost(layers);
    std::vector<std::array<std::size_t, K>> back(layers);
    std::vector<std::size_t> best(layers);
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double before = route_steps(route);
    for (int round = 0; round < 64; ++round) {
      for (auto& c : cost) c.fill(inf);
      cost[0][0] = 0;
      for (std::size_t l = 0; l + 1 < layers; ++l)
        for (std::size_t a = 0; a < count[l]; ++a) {
          if (!(cost[l][a] < inf)) continue;
          for (std::size_t b = 0; b < count[l + 1]; ++b) {
            if (known[l][a][b] == 2) continue;
            const double c = cost[l][a] + steps(pose(l, a), pose(l + 1, b));
            if (c < cost[l + 1][b]) cost[l + 1][b] = c, back[l + 1][b] = a;
          }
        }
      best[layers - 1] = 0;
      for (std::size_t l = layers - 1; l > 0; --l) best[l - 1] = back[l][best[l]];
      bool all_valid = true;
      for (std::size_t l = 0; l + 1 < layers; ++l) {
        char& k = known[l][best[l]][best[l + 1]];
        if (k == 0) k = motion_valid(pose(l, best[l]), pose(l + 1, best[l + 1])) ? 1 : 2;
        if (k == 2) all_valid = false;
      }
      if (!all_valid) continue;
      if (!(cost[layers - 1][0] < before)) return 0;
      std::vector<Pose2>& out = m.walked;
      out.assign(1, route.front());
      for (std::size_t l = 1; l < layers; ++l) {
        const Pose2 q = pose(l, best[l]);
        if (steps(out.back(), q) > 0 || l + 1 == layers) out.push_back(q);
      }
      if (steps(out[out.size() - 2], out.back()) == 0 && out.size() > 2) out.erase(out.end() - 2);
      route.assign(out.begin(), out.end());
      return before - cost[layers - 1][0];
    }
    return 0;  // too many edges struck out: the route as planned
  }

  /// The footstep planner's centre increments over `route` (walking/footsteps.hpp); 0 without
  /// step limits (RouteParams).
  double route_steps(const std::vector<Pose2>& route) const {
    if (!has_step_limits()) return 0;
    double n = 0;
    for (std::size_t k = 1; k < route.size(); ++k) n += steps(route[k - 1], route[k]);
    return n;
  }

  /// Shortens a route that passes the edge check in this planner's world and volume: the straight
  /// motion between its ends where that is valid, else as plan() shortens its own (waypoint
  /// reduction, shortcuts, reduction, re-check): e.g. routes walked one after the other, joined, or
  /// a star answer. The greedy reduction only ever skips ahead from the start, so it never tries
  /// the two ends together: a star answer between two stances a step apart runs out to the centre
  /// and back. plan() and plan_via_star() do not try it (the search's routes stay as they were
  /// measured). InvalidStart, and `route` as it was, when it does not pass the check.
  RouteResult shorten(std::vector<Pose2>& route, Rng& rng) {
    Impl& m = *impl_;
    const auto t0 = Clock::now();
    const std::size_t checks0 = m.validator.checks();
    RouteResult st;
    st.status = check_route(route) ? Status::Solved : Status::InvalidStart;
    if (st.solved()) {
      m.path.assign(route.begin(), route.end());
      finish(st, rng, StopCondition{}, true);
      if (st.solved()) route.assign(m.path.begin(), m.path.end());
    }
    st.state_checks = m.validator.checks() - checks0;
    st.seconds = seconds_since(t0);
    return st;
  }

 private:
  // A walk a -> b that keeps its heading and faces along itself (1) or straight away from it
  // (-1); 0 otherwise (it turns as it goes, sidesteps, or does not move). pull_tight's and
  // round_corners' "faced".
  static int facing_sense(const Pose2& a, const Pose2& b) {
    if (std::hypot(b.x - a.x, b.y - a.y) < 1e-6 || std::abs(angle_difference(a.yaw, b.yaw)) > 1e-6) return 0;
    const double off = std::abs(angle_difference(a.yaw, std::atan2(b.y - a.y, b.x - a.x)));
    return off < 1e-3 ? 1 : pi - off < 1e-3 ? -1 : 0;
  }
  // The edge check (a is valid; b and every pose between pass), a turn on the spot where the
  // volume turns freely answered by one query (turns_freely) instead of one per 0.05 rad.
  bool motion_valid(const Pose2& a, const Pose2& b) {
    if (!remember_motions_) return checked_motion(a, b);
    const Motion key{a.x, a.y, a.yaw, b.x, b.y, b.yaw};
    if (const auto it = motions_.find(key); it != motions_.end()) return it->second;
    const bool ok = checked_motion(a, b);
    motions_.emplace(key, ok);
    return ok;
  }
  bool checked_motion(const Pose2& a, const Pose2& b) {
    if (a.x == b.x && a.y == b.y && turns_freely(a)) return true;
    return impl_->validator.check_motion(a, b);
  }
  // remember_motions' keys: the two poses, bit for bit.
  using Motion = std::array<double, 6>;
  struct MotionHash {
    std::size_t operator()(const Motion& m) const {
      std::uint64_t h = 1469598103934665603ull;
      for (const double v : m) h = (h ^ std::bit_cast<std::uint64_t>(v)) * 1099511628211ull;
      return static_cast<std::size_t>(h);
    }
  };
  bool has_step_limits() const {
    const RouteParams& p = params_;
    return p.forward_step > 0 && p.backward_step > 0 && p.lateral_step > 0 && p.turn_step > 0;
  }
  /// The cheapest walk from a to b facing along the straight line between them (or straight away
  /// from it): turn where the volume can near a, walk, turn back near b (turn_points); fewer steps
  /// than `bound` or infinity; with `length_weight`, steps plus that many per metre of the walk
  /// (walk_forward's). `check_line`: the straight line a -> b is not a planned segment, so its
  /// pieces before the first turn and after the last are checked too. `via` gets the four poses
  /// between a and b.
  double facing_walk(const Pose2& a, const Pose2& b, bool check_line, double bound, double length_weight,
                     std::array<Pose2, 4>& via) {
    Impl& m = *impl_;
    double best = std::numeric_limits<double>::infinity(), best_length = best;
    if (std::hypot(b.x - a.x, b.y - a.y) < 1e-6) return best;
    const double along = std::atan2(b.y - a.y, b.x - a.x);
    const std::array<std::optional<Pose2>, 6> starts = turn_points(a, b, along), ends = turn_points(b, a, along);
    for (const auto& s : starts)
      for (const auto& e : ends) {
        if (!s || !e || std::hypot(e->x - s->x, e->y - s->y) < 1e-6) continue;
        const double dir = std::atan2(e->y - s->y, e->x - s->x);
        for (const double heading : {dir, wrap_angle(dir + pi)}) {
          const Pose2 turned{s->x, s->y, heading}, walked{e->x, e->y, heading};
          double c = steps(a, *s) + steps(*s, turned) + steps(turned, walked) + steps(walked, *e) + steps(*e, b);
          // Fewest steps, and of those the shortest walk.
          const double length = std::hypot(s->x - a.x, s->y - a.y) + std::hypot(e->x - s->x, e->y - s->y) +
                                std::hypot(b.x - e->x, b.y - e->y);
          c += length_weight * length;
          if (!(c < bound) || c > best || (c == best && !(length < best_length - 1e-9))) continue;
          if (check_line && !(motion_valid(a, *s) && motion_valid(*e, b))) continue;
          if (!motion_valid(*s, turned) || !motion_valid(turned, walked) ||
              !motion_valid(walked, *e))
            continue;
          best = c, best_length = length;
          via = {*s, turned, walked, *e};
        }
      }
    return best;
  }

  /// Where a segment from `end` toward `other` may turn to `heading` (or away from it) and back
  /// near `end`: the first point along it (0, 5, 10, 20, ... cm, up to half of it) where the volume
  /// turns, and the first point stepped straight back from `end` along its own heading (15, 30,
  /// 45 cm) where it turns and that `end` is reached from in a straight line; each once where it
  /// turns either way and once where it turns both ways. A walk faces one way all along, so by a
  /// table where only the short turn (to walk away backwards) fits, the point a little further out
  /// where the long one fits too is what lets it meet a far end that can only be faced forwards.
  /// The point along it is then brought back toward `end` 2.5 cm at a time while it still turns;
  /// the step back is too, and both steps back are kept (a stance some 23 cm from where it can
  /// turn steps back 25 cm, not only 30). Any may be missing.
  std::array<std::optional<Pose2>, 6> turn_points(const Pose2& end, const Pose2& other, double heading) {
    Impl& m = *impl_;
    std::array<std::optional<Pose2>, 6> found;
    const double d = std::hypot(other.x - end.x, other.y - end.y);
    // both: the volume turns there to face along the segment and to face away from it.
    const auto turns = [&](const Pose2& q, bool both) {
      const bool along = motion_valid(q, Pose2{q.x, q.y, heading});
      if (along && !both) return true;
      const bool away = motion_valid(q, Pose2{q.x, q.y, wrap_angle(heading + pi)});
      return both ? along && away : away;
    };
    for (const bool both : {false, true}) {
      std::optional<Pose2>& on_segment = found[both ? 2 : 0];
      const auto on_segment_at = [&](double off) {
        const double t = off / d;
        return Pose2{end.x + t * (other.x - end.x), end.y + t * (other.y - end.y),
                     wrap_angle(end.yaw + t * angle_difference(end.yaw, other.yaw))};
      };
      double previous = 0;
      for (int k = 0; !on_segment; ++k) {
        const double off = k == 0 ? 0.0 : k == 1 ? 0.05 : 0.1 * (k - 1);
        if (off > d / 2) break;
        if (turns(on_segment_at(off), both)) {
          // The nearest point that turns (2.5 cm apart), as for the step back below.
          double least = off;
          for (double o = off - 0.025; o > previous + 1e-9 && turns(on_segment_at(o), both); o -= 0.025) least = o;
          on_segment = on_segment_at(least);
        }
        previous = off;
      }
      // A straight step back clear to `back` is clear to any shorter one: only the turns are
      // checked on the way back in.
      static constexpr std::array<double, 3> backs{0.15, 0.30, 0.45};
      std::array<signed char, 3>& clear = steps_back_from(end);
      previous = 0;
      for (std::size_t k = 0; k < backs.size(); ++k) {
        const Pose2 q = end * Pose2{-backs[k], 0.0, 0.0};
        if (clear[k] < 0) clear[k] = motion_valid(end, q) ? 1 : 0;
        if (!clear[k]) break;  // a longer step back passes through this one
        if (turns(q, both)) {
          found[both ? 3 : 1] = q;
          // And the least step back that turns (2.5 cm apart), no further out than the turn
          // needs, beside it: the walk from it takes fewer steps, or the walk from the round
          // figure does (its line, its steps' rounding), and walk_forward weighs both.
          double least = backs[k];
          for (double b = backs[k] - 0.025; b > previous + 1e-9 && turns(end * Pose2{-b, 0.0, 0.0}, both); b -= 0.025)
            least = b;
          if (least < backs[k]) found[both ? 5 : 4] = end * Pose2{-least, 0.0, 0.0};
          break;
        }
        previous = backs[k];
      }
    }
    return found;
  }

  /// turn_points' memo of the straight steps back from `end` (Impl::steps_back).
  std::array<signed char, 3>& steps_back_from(const Pose2& end) {
    auto& memo = impl_->steps_back;
    for (auto& [at, clear] : memo)
      if (at == end) return clear;
    memo.push_back({end, {-1, -1, -1}});
    return memo.back().second;
  }

  /// Centre increments the footstep planner takes from a to b (walking/footsteps.hpp).
  double steps(const Pose2& a, const Pose2& b) const {
    return centre_increments(a, b, params_.forward_step, params_.backward_step, params_.lateral_step, params_.turn_step);
  }
  /// The same before rounding up to whole steps.
  double real_steps(const Pose2& a, const Pose2& b) const {
    return centre_increments_real(a, b, params_.forward_step, params_.backward_step, params_.lateral_step, params_.turn_step);
  }

  // Reduction, shortcuts, reduction, then the re-check of the final route. `straight_first`: the
  // straight motion between the ends is tried before the reduction, and shorten_attempts
  // shortcuts are made (shorten()).
  void finish(RouteResult& st, Rng& rng, const StopCondition& stop, bool straight_first = false) {
    Impl& m = *impl_;
    if (straight_first && m.path.size() > 2 && motion_valid(m.path.front(), m.path.back())) {
      st.removed_vertices += m.path.size() - 2;
      m.path[1] = m.path.back();
      m.path.resize(2);
    }
    st.removed_vertices += plan::reduce_vertices(m.space, m.validator, m.path);
    // Shortcuts stop only when cancelled, never on the clock: a seeded route repeats exactly. The
    // planner's own scratch (m.cum) keeps them allocation-free once it has its capacity.
    StopCondition cancel_only;
    if (stop.cancel_flag()) cancel_only.set_cancel_flag(stop.cancel_flag());
    const std::size_t attempts = straight_first ? params_.shorten_attempts : params_.shortcut_attempts;
    st.shortcuts = plan::shortcut_path(m.space, m.validator, m.path, rng, attempts, cancel_only, m.cum);
    st.removed_vertices += plan::reduce_vertices(m.space, m.validator, m.path);
    if (!plan::check_path(m.space, m.validator, m.path)) st.status = Status::RecheckFailed;
    st.length = plan::path_length(m.space, m.path);
  }

  RouteParams params_;
  std::unique_ptr<Impl> impl_;  // stable addresses: the validator points at the scene
  bool remember_motions_ = false;
  std::unordered_map<Motion, bool, MotionHash> motions_;
};

}  // namespace htamp::walking
