#pragma once
// The scenario of the file format htamp-scenario/1 (docs/formats.md): the value type, the spec's
// validation and derived geometry (table tops, object poses). Reading and writing the file:
// io/scenario_file.hpp.

#include <algorithm>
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

inline std::string list_names(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < 12; ++i) s += (i ? ", " : "") + names[i];
  if (names.size() > 12) s += ", ...";
  return s;
}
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
inline void validate_scenario(const Scenario& s, const ScenarioOptions& opt = {}) {
  auto fail = [&s](const std::string& path, const std::string& detail) {
    throw InputError(s.source, path, detail);
  };
  auto idx = [](const char* list, std::size_t i) {
    return std::string(list) + "[" + std::to_string(i) + "]";
  };

  if (!(s.room.max.x() > s.room.min.x()) || !(s.room.max.y() > s.room.min.y()))
    fail("room", "expected max > min on both axes (a room of positive extent)");

  // Names: unique across every kind, since plans and goals refer to them by name alone.
  std::map<std::string, std::string> seen;
  auto claim = [&](const std::string& name, const std::string& path) {
    auto [it, fresh] = seen.emplace(name, path);
    if (!fresh) fail(path + ".name", "duplicate name \"" + name + "\" (already used by " + it->second + ")");
  };
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) claim(s.obstacles[i].name, idx("obstacles", i));
  for (std::size_t i = 0; i < s.tables.size(); ++i) claim(s.tables[i].name, idx("tables", i));
  for (std::size_t i = 0; i < s.objects.size(); ++i) claim(s.objects[i].name, idx("objects", i));
  for (std::size_t i = 0; i < s.buttons.size(); ++i) claim(s.buttons[i].name, idx("buttons", i));
  for (std::size_t i = 0; i < s.force_fields.size(); ++i)
    claim(s.force_fields[i].name, idx("force_fields", i));

  const auto table_names = detail::names_of(s.tables);
  const auto field_names = detail::names_of(s.force_fields);
  const auto button_names = detail::names_of(s.buttons);
  const auto object_names = detail::names_of(s.objects);

  // Sizes positive and finite (C++-built scenarios skip the reader's checks).
  auto check_size = [&](const Vector3& v, const std::string& path) {
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(v[k]) || !(v[k] > 0) || v[k] > io::detail::max_magnitude)
        fail(path + ".size[" + std::to_string(k) + "]", "expected a positive, finite length");
  };
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) check_size(s.obstacles[i].size, idx("obstacles", i));
  for (std::size_t i = 0; i < s.tables.size(); ++i) check_size(s.tables[i].size, idx("tables", i));
  for (std::size_t i = 0; i < s.objects.size(); ++i) check_size(s.objects[i].size, idx("objects", i));
  for (std::size_t i = 0; i < s.force_fields.size(); ++i)
    check_size(s.force_fields[i].size, idx("force_fields", i));

  // Tables stand inside the room and apart from each other, the obstacles and the fields.
  const Rect2 room{{(s.room.min.x() + s.room.max.x()) / 2, (s.room.min.y() + s.room.max.y()) / 2, 0},
                   (s.room.max - s.room.min) / 2, 0};
  for (std::size_t i = 0; i < s.tables.size(); ++i) {
    const Rect2 fp = footprint(s.tables[i]);
    for (const Vector2& c : fp.corners())
      if (!room.contains(c, 1e-9)) fail(idx("tables", i) + ".pose", "table \"" + s.tables[i].name + "\" reaches outside the room");
    for (std::size_t j = 0; j < i; ++j)
      if (overlaps(fp, footprint(s.tables[j]), opt.overlap_tolerance))
        fail(idx("tables", i) + ".pose", "table \"" + s.tables[i].name + "\" overlaps table \"" + s.tables[j].name + "\" at the start");
    for (const ObstacleSpec& o : s.obstacles)
      if (overlaps(fp, footprint(o), opt.overlap_tolerance))
        fail(idx("tables", i) + ".pose", "table \"" + s.tables[i].name + "\" overlaps obstacle \"" + o.name + "\" at the start");
    for (const ForceFieldSpec& f : s.force_fields)
      if (overlaps(fp, footprint(f), opt.overlap_tolerance))
        fail(idx("tables", i) + ".pose", "table \"" + s.tables[i].name + "\" overlaps force field \"" + f.name + "\"");
  }

  // Objects: on a known table, fully supported, not overlapping each other.
  for (std::size_t i = 0; i < s.objects.size(); ++i) {
    const ObjectSpec& o = s.objects[i];
    const TableSpec* t = s.find_table(o.on);
    if (!t) fail(idx("objects", i) + ".on", "expected the name of a table, got \"" + o.on + "\" (tables: " + detail::list_names(table_names) + ")");
    if (!supported(*t, o.size, o.at))
      fail(idx("objects", i) + ".at", "object \"" + o.name + "\" is not fully on the top of table \"" + t->name + "\" (its footprint must lie within the table's " + std::to_string(t->size.x()) + " x " + std::to_string(t->size.y()) + " m top)");
    const Rect2 fp = object_footprint(*t, o);
    for (std::size_t j = 0; j < i; ++j) {
      const ObjectSpec& p = s.objects[j];
      if (p.on != o.on) continue;
      if (overlaps(fp, object_footprint(*t, p), opt.overlap_tolerance))
        fail(idx("objects", i) + ".at", "object \"" + o.name + "\" overlaps object \"" + p.name + "\" at the start");
    }
  }

  // Buttons inside the room, above the floor.
  for (std::size_t i = 0; i < s.buttons.size(); ++i) {
    const Vector3& p = s.buttons[i].position;
    if (!room.contains(p.head<2>(), 1e-9)) fail(idx("buttons", i) + ".position", "button \"" + s.buttons[i].name + "\" is outside the room");
    if (!(p.z() > 0)) fail(idx("buttons", i) + ".position[2]", "expected a press point above the floor (z > 0)");
  }

  // Wiring: known buttons, known fields, one entry per button, no contradictory effect.
  std::map<std::string, std::size_t> wired;
  for (std::size_t i = 0; i < s.wiring.size(); ++i) {
    const WiringSpec& w = s.wiring[i];
    const std::string p = idx("wiring", i);
    if (!s.find_button(w.button)) fail(p + ".button", "expected the name of a button, got \"" + w.button + "\" (buttons: " + detail::list_names(button_names) + ")");
    if (!wired.emplace(w.button, i).second) fail(p + ".button", "button \"" + w.button + "\" is wired twice");
    auto check_effect = [&](const WiringEffect& e, const std::string& ep) {
      for (std::size_t k = 0; k < e.enable.size(); ++k)
        if (!s.find_force_field(e.enable[k])) fail(ep + ".enable[" + std::to_string(k) + "]", "expected the name of a force field, got \"" + e.enable[k] + "\" (force fields: " + detail::list_names(field_names) + ")");
      for (std::size_t k = 0; k < e.disable.size(); ++k) {
        if (!s.find_force_field(e.disable[k])) fail(ep + ".disable[" + std::to_string(k) + "]", "expected the name of a force field, got \"" + e.disable[k] + "\" (force fields: " + detail::list_names(field_names) + ")");
        if (std::find(e.enable.begin(), e.enable.end(), e.disable[k]) != e.enable.end())
          fail(ep + ".disable[" + std::to_string(k) + "]", "force field \"" + e.disable[k] + "\" is both enabled and disabled by the same press");
      }
    };
    check_effect(w.press_down, p + ".press_down");
    check_effect(w.press_release, p + ".press_release");
  }

  // Goal keys name existing things.
  for (const auto& [obj, table] : s.goal.objects) {
    if (!s.find_object(obj)) fail("goal.objects." + obj, "expected the name of an object (objects: " + detail::list_names(object_names) + ")");
    if (!s.find_table(table)) fail("goal.objects." + obj + ".on", "expected the name of a table, got \"" + table + "\" (tables: " + detail::list_names(table_names) + ")");
  }
  for (const auto& kv : s.goal.force_fields)
    if (!s.find_force_field(kv.first)) fail("goal.force_fields." + kv.first, "expected the name of a force field (force fields: " + detail::list_names(field_names) + ")");
  for (const auto& kv : s.goal.buttons)
    if (!s.find_button(kv.first)) fail("goal.buttons." + kv.first, "expected the name of a button (buttons: " + detail::list_names(button_names) + ")");

  // The robot's start: a circle of robot_radius inside the walls, clear of boxes and enabled fields.
  const Vector2 r0(s.robot.start.x, s.robot.start.y);
  const double r = opt.robot_radius;
  if (r0.x() - r < s.room.min.x() || r0.x() + r > s.room.max.x() || r0.y() - r < s.room.min.y() ||
      r0.y() + r > s.room.max.y())
    fail("robot.start", "the robot's start (footprint radius " + std::to_string(r) + " m) is not inside the room's walls");
  for (std::size_t i = 0; i < s.obstacles.size(); ++i)
    if (footprint(s.obstacles[i]).distance(r0) < r)
      fail("robot.start", "the robot starts inside obstacle \"" + s.obstacles[i].name + "\" (footprint radius " + std::to_string(r) + " m)");
  for (std::size_t i = 0; i < s.tables.size(); ++i)
    if (footprint(s.tables[i]).distance(r0) < r)
      fail("robot.start", "the robot starts inside table \"" + s.tables[i].name + "\" (footprint radius " + std::to_string(r) + " m)");
  for (std::size_t i = 0; i < s.force_fields.size(); ++i)
    if (s.force_fields[i].enabled && footprint(s.force_fields[i]).distance(r0) < r)
      fail("robot.start", "the robot starts inside enabled force field \"" + s.force_fields[i].name + "\"");
}

/// What setting `button` to `to` does to the force fields (`fields`: name -> enabled), through the
/// scenario's wiring: the one home of that rule, for the replay of a plan (io/replay.hpp) and the
/// validator.
inline void apply_wiring(const Scenario& s, const std::string& button, ButtonState to,
                         std::map<std::string, bool>& fields) {
  const WiringSpec* w = s.find_wiring(button);
  if (!w) return;
  const WiringEffect& e = to == ButtonState::Active ? w->press_down : w->press_release;
  for (const auto& f : e.enable) fields[f] = true;
  for (const auto& f : e.disable) fields[f] = false;
}

}  // namespace htamp::io
