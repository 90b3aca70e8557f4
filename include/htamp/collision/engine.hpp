#pragma once
// The bookkeeping both backends share: the World, a dense array of the enabled objects' placed
// shapes and AABBs (brute-force AABB sweep: at tens of objects it beats a tree, see
// docs/collision.md), robot link geometry with its self-collision pair list, and the held object.
// A backend is this engine plus a narrow phase `N`:
//   bool N::intersect(const PlacedShape&, const PlacedShape&) const;      exact overlap
//   double N::distance(const PlacedShape&, const PlacedShape&) const;     when N::supports_distance
//   void N::prepare(const Shape&);   optional: called with every shape the engine is given (a world
//                                    object, a link, the held object), e.g. to build a backend's
//                                    own form of a convex hull once

#include <algorithm>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <optional>
#include <span>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "htamp/collision/concepts.hpp"
#include "htamp/collision/placed_shape.hpp"

namespace htamp::collision {

namespace detail {
/// Stack room for the placed link shapes of one query, left uninitialised: value-initialising 64
/// of them (12.8 kB) on every query took a quarter of the full state check.
struct PlacedBuffer {
  static constexpr std::size_t capacity = 64;
  alignas(PlacedShape) unsigned char bytes[capacity * sizeof(PlacedShape)];
  PlacedShape* data() noexcept { return reinterpret_cast<PlacedShape*>(bytes); }
};
static_assert(std::is_trivially_destructible_v<PlacedShape>);
}  // namespace detail

template <class Narrowphase>
class ShapeEngine {
 public:
  using htamp_concept = collision_backend_tag;
  static constexpr bool supports_distance = Narrowphase::supports_distance;

  ShapeEngine() = default;
  explicit ShapeEngine(Narrowphase narrow) : narrow_(std::move(narrow)) {}

  // --- world edits (requirement 2) ---
  ObjectId add_object(std::string_view name, const Shape& shape, const Isometry3& world_T_object) {
    const ObjectId id = world_.add(name, shape, world_T_object);
    prepare(shape);
    rebuild_active();
    return id;
  }
  void set_object_pose(ObjectId id, const Isometry3& world_T_object) {
    world_.set_pose(id, world_T_object);
    for (std::size_t i = 0; i < active_id_.size(); ++i)
      if (active_id_[i] == id) {
        active_shape_[i] = place(world_.object(id).shape, world_T_object);
        active_aabb_[i] = active_shape_[i].aabb;
      }
  }
  void set_object_enabled(ObjectId id, bool enabled) {
    world_.set_enabled(id, enabled);
    rebuild_active();
  }
  void remove_object(ObjectId id) {
    world_.remove(id);
    rebuild_active();
  }
  bool contains(ObjectId id) const noexcept { return world_.contains(id); }
  std::optional<ObjectId> find_object(std::string_view name) const noexcept {
    return world_.find(name);
  }
  const World& world() const noexcept { return world_; }

  // --- robot and held object (requirements 4, 7) ---
  void set_robot_geometry(const RobotGeometry& g) {
    links_.clear();
    self_pairs_.clear();
    frames_needed_ = 0;
    for (const LinkGeometry& l : g.links) {
      HTAMP_CHECK(l.frame >= 0, "collision: link geometry '" + l.name + "' has a negative frame");
      HTAMP_CHECK(is_valid(l.shape), "collision: link geometry '" + l.name + "' is invalid");
      links_.push_back({l.frame, l.shape, l.frame_T_shape, l.frame_T_shape.linear() != Matrix3::Identity()});
      prepare(l.shape);
      frames_needed_ = std::max(frames_needed_, static_cast<std::size_t>(l.frame) + 1);
    }
    for (std::size_t i = 0; i < links_.size(); ++i)
      for (std::size_t j = i + 1; j < links_.size(); ++j)
        if (!g.allowed.allowed(links_[i].frame, links_[j].frame))
          self_pairs_.emplace_back(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j));
    self_masks_.assign(links_.size() <= detail::PlacedBuffer::capacity ? links_.size() : 0, 0);
    if (!self_masks_.empty())
      for (const auto& [i, j] : self_pairs_) self_masks_[i] |= std::uint64_t{1} << j;
    update_held_skip();
  }
  std::size_t link_count() const noexcept { return links_.size(); }
  std::size_t self_pair_count() const noexcept { return self_pairs_.size(); }

  void attach_object(const HeldObject& h) {
    HTAMP_CHECK(h.frame >= 0, "collision: held object frame must be >= 0");
    HTAMP_CHECK(is_valid(h.shape), "collision: held object shape is invalid");
    prepare(h.shape);
    held_ = h;
    update_held_skip();
  }
  void detach_object() noexcept { held_.reset(); }
  bool holding() const noexcept { return held_.has_value(); }
  const std::optional<HeldObject>& held_object() const noexcept { return held_; }

  // --- queries (requirements 5-9); const, allocation-free ---
  bool shape_hits_world(const Shape& shape, const Isometry3& world_T_shape,
                        std::span<const ObjectId> ignore = {}) const {
    return placed_hits_world(place(shape, world_T_shape), ignore);
  }

  bool robot_hits_world(std::span<const Isometry3> world_T_frame,
                        std::span<const ObjectId> ignore = {}) const {
    check_frames(world_T_frame);
    for (const Link& l : links_)
      if (placed_hits_world(place_link(l, world_T_frame), ignore)) return true;
    return false;
  }

  bool robot_hits_self(std::span<const Isometry3> world_T_frame) const {
    check_frames(world_T_frame);
    if (self_pairs_.empty()) return false;
    // Place each link once on the stack; robots bigger than the buffer place per pair.
    constexpr std::size_t kStack = detail::PlacedBuffer::capacity;
    if (links_.size() <= kStack) {
      detail::PlacedBuffer buffer;
      PlacedShape* placed = buffer.data();
      for (std::size_t i = 0; i < links_.size(); ++i) ::new (placed + i) PlacedShape(place_link(links_[i], world_T_frame));
      return placed_links_hit_each_other(placed);
    }
    for (const auto& [i, j] : self_pairs_) {
      const PlacedShape a = place_link(links_[i], world_T_frame);
      const PlacedShape b = place_link(links_[j], world_T_frame);
      if (overlaps(a.aabb, b.aabb) && narrow_.intersect(a, b)) return true;
    }
    return false;
  }

  /// robot_in_collision (concepts.hpp) with each link placed once for the world, self and held
  /// checks together: the full state check is the standing planner's inner loop.
  bool robot_in_collision(std::span<const Isometry3> world_T_frame,
                          std::span<const ObjectId> ignore = {}) const {
    constexpr std::size_t kStack = detail::PlacedBuffer::capacity;
    if (links_.size() > kStack)
      return robot_hits_world(world_T_frame, ignore) || robot_hits_self(world_T_frame) ||
             held_hits_world(world_T_frame, ignore) || held_hits_robot(world_T_frame);
    check_frames(world_T_frame);
    detail::PlacedBuffer buffer;
    PlacedShape* placed = buffer.data();
    Aabb robot;  // of every link: the objects it misses are tested against no link
    for (std::size_t i = 0; i < links_.size(); ++i) {
      ::new (placed + i) PlacedShape(place_link(links_[i], world_T_frame));
      robot.lo = i == 0 ? placed[i].aabb.lo : robot.lo.cwiseMin(placed[i].aabb.lo);
      robot.hi = i == 0 ? placed[i].aabb.hi : robot.hi.cwiseMax(placed[i].aabb.hi);
    }
    std::array<std::uint32_t, kStack> near;
    std::size_t n_near = 0;
    bool all_near = false;  // more candidates than the buffer holds: test every object per link
    for (std::size_t k = 0; k < active_aabb_.size(); ++k) {
      if (!overlaps(robot, active_aabb_[k]) || (!ignore.empty() && is_ignored(active_id_[k], ignore))) continue;
      if (n_near == kStack) {
        all_near = true;
        break;
      }
      near[n_near++] = static_cast<std::uint32_t>(k);
    }
    for (std::size_t i = 0; i < links_.size(); ++i) {
      if (all_near) {
        if (placed_hits_world(placed[i], ignore)) return true;
        continue;
      }
      for (std::size_t c = 0; c < n_near; ++c) {
        const std::uint32_t k = near[c];
        if (overlaps(placed[i].aabb, active_aabb_[k]) && narrow_.intersect(placed[i], active_shape_[k])) return true;
      }
    }
    if (placed_links_hit_each_other(placed)) return true;
    if (!held_) return false;
    const PlacedShape h = place_held(world_T_frame);
    if (placed_hits_world(h, ignore)) return true;
    for (std::size_t i = 0; i < links_.size(); ++i)
      if (!held_skip_[i] && overlaps(h.aabb, placed[i].aabb) && narrow_.intersect(h, placed[i])) return true;
    return false;
  }

  bool held_hits_world(std::span<const Isometry3> world_T_frame,
                       std::span<const ObjectId> ignore = {}) const {
    if (!held_) return false;
    return placed_hits_world(place_held(world_T_frame), ignore);
  }

  bool held_hits_robot(std::span<const Isometry3> world_T_frame) const {
    if (!held_) return false;
    check_frames(world_T_frame);
    const PlacedShape h = place_held(world_T_frame);
    for (std::size_t i = 0; i < links_.size(); ++i) {
      if (held_skip_[i]) continue;
      const PlacedShape l = place_link(links_[i], world_T_frame);
      if (overlaps(h.aabb, l.aabb) && narrow_.intersect(h, l)) return true;
    }
    return false;
  }

  /// Requirement 9: distance to the nearest enabled, non-ignored object (0 on contact).
  double shape_distance_to_world(const Shape& shape, const Isometry3& world_T_shape,
                                 std::span<const ObjectId> ignore = {}) const
    requires Narrowphase::supports_distance
  {
    const PlacedShape q = place(shape, world_T_shape);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < active_shape_.size(); ++i) {
      if (is_ignored(active_id_[i], ignore)) continue;
      if (distance(q.aabb, active_aabb_[i]) >= best) continue;  // AABB gap bounds it below
      if (overlaps(q.aabb, active_aabb_[i]) && narrow_.intersect(q, active_shape_[i])) return 0.0;
      best = std::min(best, narrow_.distance(q, active_shape_[i]));
    }
    return best;
  }

  const Narrowphase& narrowphase() const noexcept { return narrow_; }

 private:
  void prepare(const Shape& s) {
    if constexpr (requires(Narrowphase& n) { n.prepare(s); }) narrow_.prepare(s);
  }
  struct Link {
    Index frame;
    Shape shape;
    Isometry3 frame_T_shape;
    bool rotated = true;  // frame_T_shape has a rotation (the URDF origin's rpy is not zero)
  };

  bool placed_hits_world(const PlacedShape& q, std::span<const ObjectId> ignore) const {
    const std::size_t n = active_aabb_.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (!overlaps(q.aabb, active_aabb_[i])) continue;
      if (!ignore.empty() && is_ignored(active_id_[i], ignore)) continue;
      if (narrow_.intersect(q, active_shape_[i])) return true;
    }
    return false;
  }
  // The self-collision pairs over links already placed (placed[i] is link i), in self_pairs_'
  // order. The boxes of link i are compared with those of every later link at once, without a
  // branch, into a bit mask that the pair mask filters: the pair loop's branches on 1144 box
  // tests (52 links) were 12 % of a puzzle run (docs/humanoid.md).
  // Called only for robots that fit the stack buffer (robot_hits_self, robot_in_collision), for
  // which set_robot_geometry made one mask per link.
  bool placed_links_hit_each_other(const PlacedShape* placed) const {
    const std::size_t n = links_.size();
    constexpr std::size_t kMax = detail::PlacedBuffer::capacity;
    std::array<double, kMax> lx, ly, lz, hx, hy, hz;
    for (std::size_t i = 0; i < n; ++i) {
      lx[i] = placed[i].aabb.lo.x(), ly[i] = placed[i].aabb.lo.y(), lz[i] = placed[i].aabb.lo.z();
      hx[i] = placed[i].aabb.hi.x(), hy[i] = placed[i].aabb.hi.y(), hz[i] = placed[i].aabb.hi.z();
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (!self_masks_[i]) continue;
      std::uint64_t near = 0;
      for (std::size_t j = i + 1; j < n; ++j) {
        const bool o = (lx[i] <= hx[j]) & (lx[j] <= hx[i]) & (ly[i] <= hy[j]) & (ly[j] <= hy[i]) & (lz[i] <= hz[j]) &
                       (lz[j] <= hz[i]);
        near |= static_cast<std::uint64_t>(o) << j;
      }
      for (near &= self_masks_[i]; near; near &= near - 1)
        if (narrow_.intersect(placed[i], placed[static_cast<std::size_t>(std::countr_zero(near))])) return true;
    }
    return false;
  }
  static PlacedShape place_link(const Link& l, std::span<const Isometry3> world_T_frame) {
    const Isometry3& T = world_T_frame[static_cast<std::size_t>(l.frame)];
    // Most link boxes sit unrotated on their frame (URDF rpy 0 0 0): no 3x3 product.
    if (!l.rotated) return place(l.shape, T.linear(), T * l.frame_T_shape.translation());
    return place(l.shape, T.linear() * l.frame_T_shape.linear(), T * l.frame_T_shape.translation());
  }
  PlacedShape place_held(std::span<const Isometry3> world_T_frame) const {
    const std::size_t f = static_cast<std::size_t>(held_->frame);
    HTAMP_CHECK(f < world_T_frame.size(), "collision: world_T_frame does not cover the held frame");
    const Isometry3& T = world_T_frame[f];
    return place(held_->shape, T.linear() * held_->frame_T_object.linear(),
                 T * held_->frame_T_object.translation());
  }
  void check_frames(std::span<const Isometry3> world_T_frame) const {
    HTAMP_CHECK(world_T_frame.size() >= frames_needed_,
                "collision: world_T_frame has fewer frames than the robot geometry uses");
  }
  // Links the held object may touch: those on its frame and on its allowed frames.
  void update_held_skip() {
    held_skip_.assign(links_.size(), false);
    if (!held_) return;
    const auto& allowed = held_->allowed_frames;
    for (std::size_t i = 0; i < links_.size(); ++i) {
      const Index f = links_[i].frame;
      held_skip_[i] =
          f == held_->frame || std::find(allowed.begin(), allowed.end(), f) != allowed.end();
    }
  }
  void rebuild_active() {
    active_id_.clear();
    active_shape_.clear();
    active_aabb_.clear();
    for (const WorldObject& o : world_.objects()) {
      if (!o.enabled) continue;
      active_id_.push_back(o.id);
      active_shape_.push_back(place(o.shape, o.world_T_object));
      active_aabb_.push_back(active_shape_.back().aabb);
    }
  }

  Narrowphase narrow_{};
  World world_;
  // Enabled objects, dense: the hot loop reads active_aabb_ only until an AABB overlaps.
  std::vector<ObjectId> active_id_;
  std::vector<PlacedShape> active_shape_;
  std::vector<Aabb> active_aabb_;
  std::vector<Link> links_;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> self_pairs_;
  std::vector<std::uint64_t> self_masks_;  // per link i (when they fit the buffer): bit j set for each pair (i, j)
  std::size_t frames_needed_ = 0;
  std::optional<HeldObject> held_;
  std::vector<bool> held_skip_;
};

}  // namespace htamp::collision
