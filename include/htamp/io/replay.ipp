#pragma once
// The definitions of io/replay.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/io.cpp).
#include "htamp/io/replay.hpp"

#include <map>

namespace htamp::io {

HTAMP_DECL WorldState initial_state(const Scenario& s) {
  WorldState w;
  w.robot = s.robot.start;
  for (const ObjectSpec& o : s.objects) {
    const TableSpec* t = s.find_table(o.on);
    if (!t) throw InputError(s.source, "objects." + o.name + ".on", "unknown table");
    w.objects[o.name] = {o.on, object_planar_pose(*t, o.at), t->size.z() + o.size.z() / 2};
  }
  for (const ForceFieldSpec& f : s.force_fields) w.force_fields[f.name] = f.enabled;
  for (const ButtonSpec& b : s.buttons) w.buttons[b.name] = b.state;
  return w;
}

HTAMP_DECL void apply_action(const Scenario& s, WorldState& w, const Action& a, std::size_t index,
                             const std::string& plan_name) {
  const std::string ap = "actions[" + std::to_string(index) + "]";
  auto fail = [&](const std::string& field, const std::string& detail) {
    throw InputError(plan_name, ap + "." + field, detail);
  };
  auto press = [&](const std::string& button, ButtonState to, const std::string& field) {
    if (!s.find_button(button)) fail(field, "no button \"" + button + "\" in scenario \"" + s.name + "\"");
    w.buttons[button] = to;
    apply_wiring(s, button, to, w.force_fields);
  };
  std::visit(
      [&](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, MoveAction> || std::is_same_v<T, MoveHoldingAction>) {
          if constexpr (std::is_same_v<T, MoveHoldingAction>) {
            if (!w.held || *w.held != x.object) fail("object", "moves holding \"" + x.object + "\", which is not in the hand");
          }
          w.robot = x.to;
          if (w.held) {
            ObjectPlacement& o = w.objects[*w.held];
            const Pose2 p = x.to * w.base_T_held;
            o.pose = p;
          }
        } else if constexpr (std::is_same_v<T, PickAction>) {
          auto it = w.objects.find(x.object);
          if (it == w.objects.end()) fail("object", "no object \"" + x.object + "\" in scenario \"" + s.name + "\"");
          if (w.held) fail("object", "picks \"" + x.object + "\" while holding \"" + *w.held + "\"");
          if (it->second.on.empty()) fail("object", "\"" + x.object + "\" is already held");
          w.robot = x.stance;
          const Isometry3 world_T_obj =
              isometry_from_xyz_wxyz(x.hand_pose[0], x.hand_pose[1], x.hand_pose[2], x.hand_pose[3],
                                     x.hand_pose[4], x.hand_pose[5], x.hand_pose[6]) *
              isometry_from_xyz_wxyz(x.grasp[0], x.grasp[1], x.grasp[2], x.grasp[3], x.grasp[4],
                                     x.grasp[5], x.grasp[6]);
          it->second.on.clear();
          it->second.pose = planar_of(world_T_obj);
          it->second.z = world_T_obj.translation().z();
          w.held = x.object;
          w.base_T_held = x.stance.inverse() * it->second.pose;
        } else if constexpr (std::is_same_v<T, PlaceAction>) {
          if (!w.held || *w.held != x.object) fail("object", "places \"" + x.object + "\", which is not in the hand");
          if (!s.find_table(x.table)) fail("table", "no table \"" + x.table + "\" in scenario \"" + s.name + "\"");
          w.robot = x.stance;
          ObjectPlacement& o = w.objects[x.object];
          o.on = x.table;
          o.pose = {x.object_pose[0], x.object_pose[1], wrap_angle(x.object_pose[3])};
          o.z = x.object_pose[2];
          w.held.reset();
        } else if constexpr (std::is_same_v<T, PressDownAction>) {
          w.robot = x.stance;
          press(x.button, ButtonState::Active, "button");
        } else {
          w.robot = x.stance;
          press(x.button, ButtonState::Inactive, "button");
        }
      },
      a);
}

HTAMP_DECL std::vector<WorldState> states_along(const Scenario& s, const Plan& p,
                                                const std::string& plan_name) {
  std::vector<WorldState> out;
  out.reserve(p.actions.size() + 1);
  out.push_back(initial_state(s));
  for (std::size_t i = 0; i < p.actions.size(); ++i) {
    out.push_back(out.back());
    apply_action(s, out.back(), p.actions[i], i, plan_name);
  }
  return out;
}

HTAMP_DECL FinalState final_state_of(const WorldState& w) {
  FinalState f;
  f.robot = w.robot;
  for (const auto& [name, o] : w.objects) f.objects[name] = {o.on, {o.pose.x, o.pose.y, o.z, o.pose.yaw}};
  f.force_fields = w.force_fields;
  f.buttons = w.buttons;
  return f;
}

}  // namespace htamp::io
