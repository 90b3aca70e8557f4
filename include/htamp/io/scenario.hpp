#pragma once
// The scenario of the file format htamp-scenario/1 (docs/formats.md): the value type, the spec's
// validation and derived geometry (table tops, object poses). Reading and writing the file:
// io/scenario_file.hpp.

#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "htamp/core/angles.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/types.hpp"
#include "htamp/io/detail/limits.hpp"
#include "htamp/io/error.hpp"

namespace htamp::io {

inline constexpr std::string_view scenario_format = "htamp-scenario/1";

using htamp::Side;  // the one left/right enum (core/types.hpp)
enum class ButtonState { Inactive, Active };

inline std::string_view to_string(Side s) noexcept { return s == Side::left ? "left" : "right"; }
inline std::string_view to_string(ButtonState b) noexcept {
  return b == ButtonState::Active ? "active" : "inactive";
}

struct RobotSpec {
  /// A bundled robot's name (a bare word: letters, digits, '_' or '-'), which the program that
  /// reads the scenario maps to a robot, or the path of a URDF file (anything with a '/' or a
  /// '.'), relative to the scenario file.
  std::string model;
  std::string model_path;  ///< a path resolved against the scenario's folder; "" for a name
  Side hand = Side::left;         ///< the manipulating hand
  Pose2 start;                    ///< base frame on the floor, walk-ready
};

struct Room {
  Vector2 min = Vector2::Zero(), max = Vector2::Zero();
};

/// A box standing on the floor: z from 0 to size.z(). Obstacles and tables.
struct BoxSpec {
  std::string name;
  Vector3 size = Vector3::Zero();  ///< full extents
  Pose2 pose;                      ///< centre of the footprint and heading
};
using ObstacleSpec = BoxSpec;
using TableSpec = BoxSpec;

struct ObjectSpec {
  std::string name;
  Vector3 size = Vector3::Zero();
  std::string on;  ///< the table it rests on
  Pose2 at;        ///< [u, v, yaw] of its centre on the table top, in the table's frame
  std::string color;
};

struct ButtonSpec {
  std::string name;
  Vector3 position = Vector3::Zero();  ///< world press point
  ButtonState state = ButtonState::Inactive;
};

struct ForceFieldSpec {
  std::string name;
  Vector3 size = Vector3::Zero();
  Pose2 pose;
  bool enabled = true;
};

struct WiringEffect {
  std::vector<std::string> enable, disable;
};
struct WiringSpec {
  std::string button;
  WiringEffect press_down;     ///< inactive -> active
  WiringEffect press_release;  ///< active -> inactive
};

/// Every part optional: an empty goal is already satisfied. Maps keep files deterministic.
struct Goal {
  std::map<std::string, std::string> objects;  ///< object -> table it must end on
  bool robot_at_start = false;
  std::map<std::string, bool> force_fields;
  std::map<std::string, ButtonState> buttons;
};

struct Scenario {
  std::string name, description;
  RobotSpec robot;
  Room room;
  std::vector<ObstacleSpec> obstacles;
  std::vector<TableSpec> tables;
  std::vector<ObjectSpec> objects;
  std::vector<ButtonSpec> buttons;
  std::vector<ForceFieldSpec> force_fields;
  std::vector<WiringSpec> wiring;
  Goal goal;

  std::string source;                 ///< file (or name) it was read from, for messages
  std::vector<std::string> warnings;  ///< unknown keys that were ignored

  const TableSpec* find_table(std::string_view n) const { return find(tables, n); }
  const ObjectSpec* find_object(std::string_view n) const { return find(objects, n); }
  const ButtonSpec* find_button(std::string_view n) const { return find(buttons, n); }
  const ForceFieldSpec* find_force_field(std::string_view n) const { return find(force_fields, n); }
  const WiringSpec* find_wiring(std::string_view button) const {
    for (const WiringSpec& w : wiring)
      if (w.button == button) return &w;
    return nullptr;
  }

 private:
  template <class T>
  static const T* find(const std::vector<T>& v, std::string_view n) {
    for (const T& t : v)
      if (t.name == n) return &t;
    return nullptr;
  }
};

/// Options of validation. The robot's footprint is not known to the file reader, so the
/// start-pose check uses a conservative circle the caller can set.
struct ScenarioOptions {
  double robot_radius = 0.35;     ///< the start pose must keep this circle clear of walls and boxes
  bool check_model_file = true;   ///< load_scenario: a URDF path must name an existing file
  double overlap_tolerance = 1e-6;  ///< boxes may touch; they may not interpenetrate more than this
};

// ---------------------------------------------------------------------------------------------
// Planar geometry of the scenario

/// An oriented rectangle on the floor (a footprint or a table top).
struct Rect2 {
  Pose2 pose;
  Vector2 half = Vector2::Zero();  ///< half extents along the rectangle's own x and y
  double z = 0;                    ///< height (table top); 0 for footprints

  Vector2 axis_x() const { return {std::cos(pose.yaw), std::sin(pose.yaw)}; }
  Vector2 axis_y() const { return {-std::sin(pose.yaw), std::cos(pose.yaw)}; }
  Vector2 center() const { return {pose.x, pose.y}; }
  std::array<Vector2, 4> corners() const {
    const Vector2 c = center(), ax = axis_x() * half.x(), ay = axis_y() * half.y();
    return {c - ax - ay, c + ax - ay, c + ax + ay, c - ax + ay};
  }
  /// p in the rectangle's own frame.
  Vector2 local(const Vector2& p) const {
    const Vector2 d = p - center();
    return {d.dot(axis_x()), d.dot(axis_y())};
  }
  bool contains(const Vector2& p, double tol = 1e-9) const {
    const Vector2 l = local(p);
    return std::abs(l.x()) <= half.x() + tol && std::abs(l.y()) <= half.y() + tol;
  }
  /// Euclidean distance from p to the rectangle (0 inside).
  double distance(const Vector2& p) const {
    const Vector2 l = local(p);
    const double dx = std::max(std::abs(l.x()) - half.x(), 0.0);
    const double dy = std::max(std::abs(l.y()) - half.y(), 0.0);
    return std::hypot(dx, dy);
  }
};

/// True if a and b interpenetrate by more than `tol` (separating-axis test); touching is fine.
inline bool overlaps(const Rect2& a, const Rect2& b, double tol = 1e-6) {
  const std::array<Vector2, 4> axes{a.axis_x(), a.axis_y(), b.axis_x(), b.axis_y()};
  const auto ca = a.corners(), cb = b.corners();
  for (const Vector2& n : axes) {
    double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
    for (const Vector2& c : ca) amin = std::min(amin, c.dot(n)), amax = std::max(amax, c.dot(n));
    for (const Vector2& c : cb) bmin = std::min(bmin, c.dot(n)), bmax = std::max(bmax, c.dot(n));
    if (amax <= bmin + tol || bmax <= amin + tol) return false;
  }
  return true;
}

/// The footprint of a box on the floor.
inline Rect2 footprint(const Vector3& size, const Pose2& pose) {
  return {pose, Vector2(size.x() / 2, size.y() / 2), 0.0};
}
inline Rect2 footprint(const BoxSpec& b) { return footprint(b.size, b.pose); }
inline Rect2 footprint(const ForceFieldSpec& f) { return footprint(f.size, f.pose); }

/// The top face of a table: its footprint at the table's height.
inline Rect2 table_top(const TableSpec& t) {
  Rect2 r = footprint(t);
  r.z = t.size.z();
  return r;
}

/// The planar pose of an object resting at table-frame [u, v, yaw] on `table`.
inline Pose2 object_planar_pose(const TableSpec& table, const Pose2& at) { return table.pose * at; }

/// World pose of an object's centre: its bottom on the table top, centred at table * (u, v).
inline Isometry3 object_world_pose(const TableSpec& table, const ObjectSpec& object) {
  const Pose2 p = object_planar_pose(table, object.at);
  return p.to_isometry(table.size.z() + object.size.z() / 2);
}
/// The same for an object of the scenario, by its start placement. Throws if its table is unknown.
inline Isometry3 object_world_pose(const Scenario& s, const ObjectSpec& object) {
  const TableSpec* t = s.find_table(object.on);
  if (!t) throw InputError(s.source, "objects." + object.name + ".on", "unknown table");
  return object_world_pose(*t, object);
}

/// The footprint of an object at its start placement (world frame, at table-top height).
inline Rect2 object_footprint(const TableSpec& table, const ObjectSpec& object) {
  Rect2 r = footprint(object.size, object_planar_pose(table, object.at));
  r.z = table.size.z();
  return r;
}

/// Does the table top support the whole footprint of an object at `at`?
inline bool supported(const TableSpec& table, const Vector3& object_size, const Pose2& at) {
  const Rect2 top = table_top(table);
  const Rect2 fp = footprint(object_size, object_planar_pose(table, at));
  for (const Vector2& c : fp.corners())
    if (!top.contains(c)) return false;
  return true;
}

// ---------------------------------------------------------------------------------------------
// Validation of the meaning (names, placements, overlaps); shape checks happen while reading.

namespace detail {

HTAMP_DECL std::string list_names(const std::vector<std::string>& names);
template <class T>
std::vector<std::string> names_of(const std::vector<T>& v) {
  std::vector<std::string> n;
  for (const T& t : v) n.push_back(t.name);
  return n;
}

}  // namespace detail

/// Checks everything the spec's "Errors" paragraph asks beyond shape: names known and unique,
/// objects supported by their tables, nothing overlapping at the start, robot start clear.
/// Throws InputError naming `s.source` and the JSON path of the offending value.
HTAMP_DECL void validate_scenario(const Scenario& s, const ScenarioOptions& opt = {});

/// What setting `button` to `to` does to the force fields (`fields`: name -> enabled), through the
/// scenario's wiring: the one home of that rule, for the replay of a plan (io/replay.hpp) and the
/// validator.
HTAMP_DECL void apply_wiring(const Scenario& s, const std::string& button, ButtonState to,
                             std::map<std::string, bool>& fields);

}  // namespace htamp::io

#if HTAMP_HEADER_ONLY
#include "htamp/io/scenario.ipp"
#endif
