#pragma once
// The definitions of io/scenario.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/io.cpp).
#include "htamp/io/scenario.hpp"

#include <algorithm>

namespace htamp::io::detail {

HTAMP_DECL std::string list_names(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string s;
  for (std::size_t i = 0; i < names.size() && i < 12; ++i) s += (i ? ", " : "") + names[i];
  if (names.size() > 12) s += ", ...";
  return s;
}

}  // namespace htamp::io::detail

namespace htamp::io {

HTAMP_DECL void validate_scenario(const Scenario& s, const ScenarioOptions& opt) {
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

HTAMP_DECL void apply_wiring(const Scenario& s, const std::string& button, ButtonState to,
                             std::map<std::string, bool>& fields) {
  const WiringSpec* w = s.find_wiring(button);
  if (!w) return;
  const WiringEffect& e = to == ButtonState::Active ? w->press_down : w->press_release;
  for (const auto& f : e.enable) fields[f] = true;
  for (const auto& f : e.disable) fields[f] = false;
}

}  // namespace htamp::io
