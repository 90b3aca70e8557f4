#pragma once
// The world states along a plan, derived from the scenario's start and the plan's actions:
// objects change at pick / place, buttons and (through the wiring) force fields at presses.
// The one replay of a plan's world state: the pictures (svg.hpp, replay_html.hpp) draw it, the
// planner writes its final_state from it (final_state_of), and the validator advances its discrete
// state with apply_action (humanoid/validate.hpp).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "htamp/core/pose.hpp"
#include "htamp/io/error.hpp"
#include "htamp/io/plan.hpp"
#include "htamp/io/scenario.hpp"

namespace htamp::io {

struct ObjectPlacement {
  std::string on;                 ///< the table; empty while held
  Pose2 pose;                     ///< planar pose of the centre (while held: as carried)
  double z = 0;                   ///< height of the centre
  friend bool operator==(const ObjectPlacement&, const ObjectPlacement&) = default;
};

struct WorldState {
  Pose2 robot;
  std::map<std::string, ObjectPlacement> objects;
  std::optional<std::string> held;  ///< the object in the hand, if any
  Pose2 base_T_held;                ///< the held object's planar pose in the robot's base frame
  std::map<std::string, bool> force_fields;
  std::map<std::string, ButtonState> buttons;
};

/// The state at the start of the scenario.
inline WorldState initial_state(const Scenario& s) {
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

/// Applies action number `index` of a plan to `w`. Names the plan cannot mean in this scenario
/// (an unknown object, placing what is not held) throw InputError on `plan_name`, `actions[i]...`.
inline void apply_action(const Scenario& s, WorldState& w, const Action& a, std::size_t index,
                         const std::string& plan_name = "<plan>") {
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

/// states[0] is the start; states[i + 1] the state after actions[i].
inline std::vector<WorldState> states_along(const Scenario& s, const Plan& p,
                                            const std::string& plan_name = "<plan>") {
  std::vector<WorldState> out;
  out.reserve(p.actions.size() + 1);
  out.push_back(initial_state(s));
  for (std::size_t i = 0; i < p.actions.size(); ++i) {
    out.push_back(out.back());
    apply_action(s, out.back(), p.actions[i], i, plan_name);
  }
  return out;
}

/// The plan file's final_state of a state: objects as [x, y, z, yaw] on their tables.
inline FinalState final_state_of(const WorldState& w) {
  FinalState f;
  f.robot = w.robot;
  for (const auto& [name, o] : w.objects) f.objects[name] = {o.on, {o.pose.x, o.pose.y, o.z, o.pose.yaw}};
  f.force_fields = w.force_fields;
  f.buttons = w.buttons;
  return f;
}

}  // namespace htamp::io
