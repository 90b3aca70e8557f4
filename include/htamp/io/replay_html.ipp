#pragma once
// The definitions of io/replay_html.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/io.cpp).
#include "htamp/io/replay_html.hpp"

#include <array>
#include <cctype>
#include <map>
#include <type_traits>
#include <variant>

#include "htamp/io/detail/markup.hpp"
#include "htamp/io/detail/replay_page.hpp"

namespace htamp::io::detail {

inline nlohmann::json viewer_pose2(const Pose2& p) { return nlohmann::json::array({p.x, p.y, p.yaw}); }

/// JSON text safe inside <script>: '<', '>' and '&' only occur in strings, where \u escapes mean the same.
inline std::string script_safe_json(const nlohmann::json& j) {
  const std::string s = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string out;
  out.reserve(s.size() + 64);
  for (char c : s) {
    if (c == '<') out += "\\u003c";
    else if (c == '>') out += "\\u003e";
    else if (c == '&') out += "\\u0026";
    else out += c;
  }
  return out;
}

/// Script text safe inside <script>: "</script" cannot end the element early.
inline std::string script_safe_js(std::string_view js) {
  std::string out(js);
  for (std::size_t at = 0; (at = out.find("</", at)) != std::string::npos; at += 3) {
    std::string_view rest = std::string_view(out).substr(at + 2, 6);
    std::string low;
    for (char c : rest) low += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (low == "script") out.replace(at, 2, "<\\/");
  }
  return out;
}

inline nlohmann::json viewer_robot_json(const ViewerRobot& r, const Plan& p, Side hand) {
  using J = nlohmann::json;
  std::map<std::string, int> column;
  for (std::size_t k = 0; k < p.joint_names.size(); ++k) column.emplace(p.joint_names[k], static_cast<int>(k));
  J bodies = J::array();
  for (std::size_t i = 0; i < r.bodies.size(); ++i) {
    const ViewerBody& b = r.bodies[i];
    if (i == 0 ? b.parent != -1 : (b.parent < 0 || static_cast<std::size_t>(b.parent) >= i))
      throw Error("replay_html: robot body " + std::to_string(i) + " (" + b.name + ") has parent " +
                  std::to_string(b.parent) + "; bodies must list parents first, the root alone at 0");
    static constexpr const char* types[] = {"floating", "fixed", "revolute", "prismatic"};
    const auto c = column.find(b.name);
    bodies.push_back({{"name", b.name},
                      {"type", types[static_cast<int>(b.type)]},
                      {"parent", b.parent},
                      {"origin", b.origin},
                      {"axis", b.axis},
                      {"col", c == column.end() || i == 0 ? -1 : c->second},
                      {"rest", b.rest}});
  }
  J shapes = J::array();
  for (const ViewerShape& s : r.shapes) {
    if (s.body >= r.bodies.size()) throw Error("replay_html: shape " + s.name + " on a body the robot does not have");
    static constexpr const char* kinds[] = {"box", "sphere", "cylinder", "capsule", "hull"};
    J o = {{"body", s.body}, {"kind", kinds[static_cast<int>(s.kind)]}, {"origin", s.origin},
           {"size", s.size}, {"name", s.name}};
    if (s.kind == ViewerShape::Kind::Hull) {
      o["vertices"] = s.vertices;
      o["faces"] = s.faces;
    }
    shapes.push_back(std::move(o));
  }
  J frames = J::array();
  for (const ViewerFrame& f : r.frames) {
    if (f.body >= r.bodies.size()) throw Error("replay_html: frame " + f.name + " on a body the robot does not have");
    frames.push_back({{"name", f.name}, {"body", f.body}, {"origin", f.origin}});
  }
  const std::string& hand_frame = hand == Side::left ? r.left_hand : r.right_hand;
  bool found = false;
  for (const ViewerFrame& f : r.frames) found = found || f.name == hand_frame;
  if (!found) throw Error("replay_html: the robot has no frame \"" + hand_frame + "\" for its " +
                          std::string(to_string(hand)) + " hand");
  return {{"name", r.name},   {"bodies", bodies},           {"shapes", shapes},
          {"frames", frames}, {"hand_frame", hand_frame},   {"base_T_root", r.base_T_root},
          {"foot", r.foot},   {"joints", p.joint_names.size()}};
}

inline nlohmann::json viewer_scene_json(const Scenario& s) {
  using J = nlohmann::json;
  auto box = [](const BoxSpec& b) {
    return J{{"name", b.name}, {"size", {b.size.x(), b.size.y(), b.size.z()}}, {"pose", viewer_pose2(b.pose)}};
  };
  J obstacles = J::array(), tables = J::array(), objects = J::array(), buttons = J::array(), fields = J::array();
  for (const auto& o : s.obstacles) obstacles.push_back(box(o));
  for (const auto& t : s.tables) tables.push_back(box(t));
  for (const auto& o : s.objects)
    objects.push_back({{"name", o.name}, {"size", {o.size.x(), o.size.y(), o.size.z()}}, {"color", o.color}});
  for (const auto& b : s.buttons)
    buttons.push_back({{"name", b.name}, {"position", {b.position.x(), b.position.y(), b.position.z()}}});
  for (const auto& f : s.force_fields)
    fields.push_back({{"name", f.name}, {"size", {f.size.x(), f.size.y(), f.size.z()}}, {"pose", viewer_pose2(f.pose)}});
  return {{"name", s.name},
          {"description", s.description},
          {"room", {{"min", {s.room.min.x(), s.room.min.y()}}, {"max", {s.room.max.x(), s.room.max.y()}}}},
          {"start", viewer_pose2(s.robot.start)},
          {"obstacles", obstacles},
          {"tables", tables},
          {"objects", objects},
          {"buttons", buttons},
          {"fields", fields}};
}

inline nlohmann::json viewer_state_json(const WorldState& w) {
  using J = nlohmann::json;
  J objects = J::object(), fields = J::object(), buttons = J::object();
  for (const auto& [name, o] : w.objects)
    objects[name] = {{"on", o.on}, {"pose", {o.pose.x, o.pose.y, o.z, o.pose.yaw}}};
  for (const auto& [name, on] : w.force_fields) fields[name] = on;
  for (const auto& [name, b] : w.buttons) buttons[name] = to_string(b);
  return {{"robot", viewer_pose2(w.robot)},
          {"objects", objects},
          {"held", w.held ? J(*w.held) : J()},
          {"fields", fields},
          {"buttons", buttons}};
}

/// A short name of an action for the page's panel: "pick blue_1", "place red_2 on B", "move".
inline std::string viewer_action_label(const Action& a) {
  std::string title(action_type(a));
  std::visit(
      [&](const auto& x) {
        if constexpr (requires { x.button; }) title += " " + x.button;
        else if constexpr (requires { x.table; }) title += " " + x.object + " on " + x.table;
        else if constexpr (requires { x.object; }) title += " " + x.object;
      },
      a);
  return title;
}

inline nlohmann::json viewer_actions_json(const Plan& p) {
  using J = nlohmann::json;
  auto configs = [](const std::vector<const Trajectory*>& parts) {
    J out = J::array();
    for (const Trajectory* t : parts)
      for (const BodyConfiguration& c : *t) {
        J row = J::array();
        for (double v : c.base) row.push_back(v);
        for (double v : c.joints) row.push_back(v);
        out.push_back(std::move(row));
      }
    return out;
  };
  J actions = J::array();
  for (std::size_t i = 0; i < p.actions.size(); ++i) {
    const Action& a = p.actions[i];
    J o = {{"index", i}, {"type", action_type(a)}, {"label", viewer_action_label(a)}};
    std::visit(
        [&](const auto& x) {
          using T = std::decay_t<decltype(x)>;
          if constexpr (std::is_same_v<T, MoveAction> || std::is_same_v<T, MoveHoldingAction>) {
            J route = J::array();
            for (const Pose2& q : x.route) route.push_back(viewer_pose2(q));
            if (route.empty()) route = J::array({viewer_pose2(x.from), viewer_pose2(x.to)});
            o["route"] = route;
            J steps = J::array();
            for (const Footstep& f : p.footsteps)
              if (f.action == i) steps.push_back({{"foot", to_string(f.foot)}, {"pose", viewer_pose2(f.pose)}});
            o["footsteps"] = steps;
          } else {
            o["stance"] = viewer_pose2(x.stance);
            if constexpr (requires { x.approach; }) {
              o["configs"] = configs({&x.approach, &x.depart});
              o["switch_at"] = x.approach.size();  // the discrete state changes where depart begins
            } else {
              o["configs"] = configs({&x.trajectory});
            }
            if constexpr (std::is_same_v<T, PickAction>) {
              o["object"] = x.object;
              o["hand_pose"] = x.hand_pose;
              o["grasp"] = x.grasp;
            } else if constexpr (std::is_same_v<T, PlaceAction>) {
              o["object"] = x.object;
            } else {
              o["button"] = x.button;
            }
          }
        },
        a);
    actions.push_back(std::move(o));
  }
  return actions;
}

}  // namespace htamp::io::detail

namespace htamp::io {

HTAMP_DECL nlohmann::json replay_data(const Scenario& s, const Plan& p, const ViewerRobot& robot,
                                      const std::string& plan_name) {
  if (!p.scenario.empty() && p.scenario != s.name)
    throw InputError(plan_name, "scenario",
                     "the plan is for scenario \"" + p.scenario + "\", not \"" + s.name + "\"");
  const std::size_t nj = p.joint_names.size();
  for (std::size_t i = 0; i < p.actions.size(); ++i)
    std::visit(
        [&](const auto& x) {
          auto check = [&](const Trajectory& t, const char* field) {
            for (std::size_t k = 0; k < t.size(); ++k)
              if (t[k].joints.size() != nj)
                throw InputError(plan_name, "actions[" + std::to_string(i) + "]." + field + "[" + std::to_string(k) + "].joints",
                                 "has " + std::to_string(t[k].joints.size()) + " joint positions, joint_names has " +
                                     std::to_string(nj));
          };
          if constexpr (requires { x.approach; }) check(x.approach, "approach"), check(x.depart, "depart");
          if constexpr (requires { x.trajectory; }) check(x.trajectory, "trajectory");
        },
        p.actions[i]);
  nlohmann::json states = nlohmann::json::array();
  for (const WorldState& w : states_along(s, p, plan_name)) states.push_back(detail::viewer_state_json(w));
  return {{"format", "htamp-replay/1"},
          {"plan", {{"scenario", p.scenario}, {"solved", p.solved}, {"reason", p.reason},
                    {"strategy", p.strategy}, {"seed", p.seed}, {"joint_names", p.joint_names}}},
          {"hand", to_string(s.robot.hand)},
          {"robot", detail::viewer_robot_json(robot, p, s.robot.hand)},
          {"scene", detail::viewer_scene_json(s)},
          {"actions", detail::viewer_actions_json(p)},
          {"states", states}};
}

HTAMP_DECL std::string render_replay_html(const Scenario& s, const Plan& p, const ViewerRobot& robot,
                                          std::string_view three_js, const ReplayHtmlOptions& opt,
                                          const std::string& plan_name) {
  const std::string title = opt.title.empty() ? "htamp replay: " + s.name : opt.title;
  std::string html;
  html.reserve(three_js.size() + (std::size_t{1} << 20));
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  html += detail::xml_escape(title);
  html += "</title>\n<style>\n";
  html += detail::replay_page_css;
  html += "</style>\n</head>\n<body>\n";
  html += "<pre id=\"htamp-state\" hidden>{}</pre>\n";
  // First script: errors anywhere later (three.js, the data, the replay) land in the DOM state.
  html += "<script>\n";
  html += detail::replay_page_error_hook;
  html += "</script>\n<script type=\"application/json\" id=\"htamp-data\">";
  html += detail::script_safe_json(replay_data(s, p, robot, plan_name));
  html += "</script>\n<script id=\"htamp-three\">\n";
  html += detail::script_safe_js(three_js);
  html += "\n</script>\n<script id=\"htamp-main\">\n";
  html += detail::replay_page_js;
  html += "</script>\n</body>\n</html>\n";
  return html;
}

}  // namespace htamp::io
