#pragma once
// The definitions of io/scenario_file.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/io.cpp).
#include "htamp/io/scenario_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "htamp/io/detail/json_reader.hpp"
#include "htamp/io/detail/json_writer.hpp"

namespace htamp::io::detail {

inline Pose2 read_pose2(const Reader& rd, const Json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3)
    rd.fail(path, "expected a planar pose [x, y, yaw], got " + describe(j));
  return {rd.number(j[0], path + "[0]"), rd.number(j[1], path + "[1]"),
          wrap_angle(rd.angle(j[2], path + "[2]"))};
}

inline Vector3 read_size(const Reader& rd, const Json& j, const std::string& path) {
  auto a = rd.numbers<3>(j, path, [&rd](const Json& v, const std::string& p) { return rd.positive(v, p); });
  return {a[0], a[1], a[2]};
}

inline std::vector<std::string> read_names(const Reader& rd, const Json& j, const std::string& path) {
  rd.array(j, path);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(rd.name(j[i], Reader::at(path, i)));
  return out;
}

/// Colours go into SVG attributes: a CSS name or #rgb / #rrggbb, nothing else.
inline std::string read_color(const Reader& rd, const Json& j, const std::string& path) {
  std::string c = rd.string(j, path);
  auto is_hex = [](char ch) { return std::isxdigit(static_cast<unsigned char>(ch)) != 0; };
  bool ok = !c.empty() && c.size() <= 32;
  if (ok && c[0] == '#') {
    ok = (c.size() == 4 || c.size() == 7) && std::all_of(c.begin() + 1, c.end(), is_hex);
  } else {
    ok = ok && std::all_of(c.begin(), c.end(), [](char ch) { return std::isalpha(static_cast<unsigned char>(ch)) != 0; });
  }
  if (!ok) rd.fail(path, "expected a colour name (\"blue\") or #rgb / #rrggbb, got " + describe(j));
  return c;
}

}  // namespace htamp::io::detail

namespace htamp::io {

HTAMP_DECL Scenario parse_scenario(std::string_view json_text, const std::string& source_name,
                                   const ScenarioOptions& opt) {
  using detail::Json;
  using detail::Reader;
  Scenario s;
  s.source = source_name;
  const Reader rd(source_name, &s.warnings);
  const Json doc = detail::parse_strict(json_text, source_name);
  rd.object(doc, "");
  rd.check_keys(doc, "", {"format", "name", "description", "robot", "room", "obstacles", "tables",
                          "objects", "buttons", "force_fields", "wiring", "goal"});

  const Json& fmt = rd.require(doc, "", "format");
  if (!fmt.is_string() || fmt.get<std::string>() != scenario_format)
    rd.fail("format", "expected \"" + std::string(scenario_format) + "\", got " + detail::describe(fmt));
  s.name = rd.name(rd.require(doc, "", "name"), "name");
  s.description = rd.string(rd.require(doc, "", "description"), "description");

  {  // robot
    const Json& j = rd.object(rd.require(doc, "", "robot"), "robot");
    rd.check_keys(j, "robot", {"model", "hand", "start"});
    const Json& m = rd.require(j, "robot", "model");
    if (!m.is_string() || m.get<std::string>().empty())
      rd.fail("robot.model", "expected a bundled robot's name or the path of a URDF file, got " + detail::describe(m));
    s.robot.model = m.get<std::string>();
    if (s.robot.model.find('\0') != std::string::npos) rd.fail("robot.model", "expected a path without NUL bytes");
    if (!is_robot_name(s.robot.model)) {
      const std::filesystem::path base = std::filesystem::path(source_name).parent_path();
      s.robot.model_path = (base / s.robot.model).lexically_normal().string();
    }
    s.robot.hand = rd.choice(rd.require(j, "robot", "hand"), "robot.hand", {"left", "right"}) == 0
                       ? Side::left
                       : Side::right;
    s.robot.start = detail::read_pose2(rd, rd.require(j, "robot", "start"), "robot.start");
  }
  {  // room
    const Json& j = rd.object(rd.require(doc, "", "room"), "room");
    rd.check_keys(j, "room", {"min", "max"});
    auto mn = rd.numbers<2>(rd.require(j, "room", "min"), "room.min");
    auto mx = rd.numbers<2>(rd.require(j, "room", "max"), "room.max");
    s.room.min = {mn[0], mn[1]};
    s.room.max = {mx[0], mx[1]};
  }
  auto read_boxes = [&](const char* key) {
    std::vector<BoxSpec> out;
    const Json& a = rd.array(rd.require(doc, "", key), key);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = Reader::at(key, i);
      const Json& j = rd.object(a[i], p);
      rd.check_keys(j, p, {"name", "size", "pose"});
      BoxSpec b;
      b.name = rd.name(rd.require(j, p, "name"), p + ".name");
      b.size = detail::read_size(rd, rd.require(j, p, "size"), p + ".size");
      b.pose = detail::read_pose2(rd, rd.require(j, p, "pose"), p + ".pose");
      out.push_back(std::move(b));
    }
    return out;
  };
  s.obstacles = read_boxes("obstacles");
  s.tables = read_boxes("tables");
  {
    const Json& a = rd.array(rd.require(doc, "", "objects"), "objects");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = Reader::at("objects", i);
      const Json& j = rd.object(a[i], p);
      rd.check_keys(j, p, {"name", "size", "on", "at", "color"});
      ObjectSpec o;
      o.name = rd.name(rd.require(j, p, "name"), p + ".name");
      o.size = detail::read_size(rd, rd.require(j, p, "size"), p + ".size");
      o.on = rd.name(rd.require(j, p, "on"), p + ".on");
      o.at = detail::read_pose2(rd, rd.require(j, p, "at"), p + ".at");
      o.color = detail::read_color(rd, rd.require(j, p, "color"), p + ".color");
      s.objects.push_back(std::move(o));
    }
  }
  {
    const Json& a = rd.array(rd.require(doc, "", "buttons"), "buttons");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = Reader::at("buttons", i);
      const Json& j = rd.object(a[i], p);
      rd.check_keys(j, p, {"name", "position", "state"});
      ButtonSpec b;
      b.name = rd.name(rd.require(j, p, "name"), p + ".name");
      auto pos = rd.numbers<3>(rd.require(j, p, "position"), p + ".position");
      b.position = {pos[0], pos[1], pos[2]};
      b.state = rd.choice(rd.require(j, p, "state"), p + ".state", {"inactive", "active"}) == 0
                    ? ButtonState::Inactive
                    : ButtonState::Active;
      s.buttons.push_back(std::move(b));
    }
  }
  {
    const Json& a = rd.array(rd.require(doc, "", "force_fields"), "force_fields");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = Reader::at("force_fields", i);
      const Json& j = rd.object(a[i], p);
      rd.check_keys(j, p, {"name", "size", "pose", "enabled"});
      ForceFieldSpec f;
      f.name = rd.name(rd.require(j, p, "name"), p + ".name");
      f.size = detail::read_size(rd, rd.require(j, p, "size"), p + ".size");
      f.pose = detail::read_pose2(rd, rd.require(j, p, "pose"), p + ".pose");
      f.enabled = rd.boolean(rd.require(j, p, "enabled"), p + ".enabled");
      s.force_fields.push_back(std::move(f));
    }
  }
  {
    const Json& a = rd.array(rd.require(doc, "", "wiring"), "wiring");
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::string p = Reader::at("wiring", i);
      const Json& j = rd.object(a[i], p);
      rd.check_keys(j, p, {"button", "press_down", "press_release"});
      WiringSpec w;
      w.button = rd.name(rd.require(j, p, "button"), p + ".button");
      auto effect = [&](const char* key) {
        const std::string ep = p + "." + key;
        const Json& e = rd.object(rd.require(j, p, key), ep);
        rd.check_keys(e, ep, {"enable", "disable"});
        return WiringEffect{detail::read_names(rd, rd.require(e, ep, "enable"), ep + ".enable"),
                            detail::read_names(rd, rd.require(e, ep, "disable"), ep + ".disable")};
      };
      w.press_down = effect("press_down");
      w.press_release = effect("press_release");
      s.wiring.push_back(std::move(w));
    }
  }
  {  // goal: every key optional
    const Json& g = rd.object(rd.require(doc, "", "goal"), "goal");
    rd.check_keys(g, "goal", {"objects", "robot_at_start", "force_fields", "buttons"});
    if (const Json* o = rd.optional(g, "goal", "objects")) {
      rd.object(*o, "goal.objects");
      for (auto it = o->begin(); it != o->end(); ++it) {
        const std::string p = "goal.objects." + it.key();
        rd.object(*it, p);
        rd.check_keys(*it, p, {"on"});
        s.goal.objects[it.key()] = rd.name(rd.require(*it, p, "on"), p + ".on");
      }
    }
    if (const Json* r = rd.optional(g, "goal", "robot_at_start"))
      s.goal.robot_at_start = rd.boolean(*r, "goal.robot_at_start");
    if (const Json* f = rd.optional(g, "goal", "force_fields")) {
      rd.object(*f, "goal.force_fields");
      for (auto it = f->begin(); it != f->end(); ++it)
        s.goal.force_fields[it.key()] = rd.boolean(*it, "goal.force_fields." + it.key());
    }
    if (const Json* b = rd.optional(g, "goal", "buttons")) {
      rd.object(*b, "goal.buttons");
      for (auto it = b->begin(); it != b->end(); ++it)
        s.goal.buttons[it.key()] =
            rd.choice(*it, "goal.buttons." + it.key(), {"inactive", "active"}) == 0
                ? ButtonState::Inactive
                : ButtonState::Active;
    }
  }

  validate_scenario(s, opt);
  return s;
}

HTAMP_DECL std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, "", "is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "cannot open the file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "error while reading the file");
  return ss.str();
}

HTAMP_DECL Scenario load_scenario(const std::string& path, const ScenarioOptions& opt) {
  Scenario s = parse_scenario(read_text_file(path), path, opt);
  if (opt.check_model_file && !s.robot.model_path.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(s.robot.model_path, ec))
      throw InputError(path, "robot.model", "expected a bundled robot's name or the path of a URDF file; \"" +
                                                s.robot.model_path + "\" is not a file");
  }
  return s;
}

HTAMP_DECL nlohmann::ordered_json scenario_to_json(const Scenario& s) {
  using J = nlohmann::ordered_json;
  auto pose = [](const Pose2& p) { return J::array({p.x, p.y, p.yaw}); };
  auto vec3 = [](const Vector3& v) { return J::array({v.x(), v.y(), v.z()}); };
  auto box = [&](const BoxSpec& b) { return J{{"name", b.name}, {"size", vec3(b.size)}, {"pose", pose(b.pose)}}; };
  J j;
  j["format"] = scenario_format;
  j["name"] = s.name;
  j["description"] = s.description;
  j["robot"] = {{"model", s.robot.model}, {"hand", to_string(s.robot.hand)}, {"start", pose(s.robot.start)}};
  j["room"] = {{"min", J::array({s.room.min.x(), s.room.min.y()})},
               {"max", J::array({s.room.max.x(), s.room.max.y()})}};
  j["obstacles"] = J::array();
  for (const auto& b : s.obstacles) j["obstacles"].push_back(box(b));
  j["tables"] = J::array();
  for (const auto& b : s.tables) j["tables"].push_back(box(b));
  j["objects"] = J::array();
  for (const auto& o : s.objects)
    j["objects"].push_back({{"name", o.name}, {"size", vec3(o.size)}, {"on", o.on}, {"at", pose(o.at)}, {"color", o.color}});
  j["buttons"] = J::array();
  for (const auto& b : s.buttons)
    j["buttons"].push_back({{"name", b.name}, {"position", vec3(b.position)}, {"state", to_string(b.state)}});
  j["force_fields"] = J::array();
  for (const auto& f : s.force_fields)
    j["force_fields"].push_back({{"name", f.name}, {"size", vec3(f.size)}, {"pose", pose(f.pose)}, {"enabled", f.enabled}});
  j["wiring"] = J::array();
  auto effect = [](const WiringEffect& e) { return J{{"enable", e.enable}, {"disable", e.disable}}; };
  for (const auto& w : s.wiring)
    j["wiring"].push_back({{"button", w.button}, {"press_down", effect(w.press_down)}, {"press_release", effect(w.press_release)}});
  J g = J::object();
  if (!s.goal.objects.empty()) {
    g["objects"] = J::object();
    for (const auto& [o, t] : s.goal.objects) g["objects"][o] = {{"on", t}};
  }
  g["robot_at_start"] = s.goal.robot_at_start;
  if (!s.goal.force_fields.empty()) {
    g["force_fields"] = J::object();
    for (const auto& [f, e] : s.goal.force_fields) g["force_fields"][f] = e;
  }
  if (!s.goal.buttons.empty()) {
    g["buttons"] = J::object();
    for (const auto& [b, st] : s.goal.buttons) g["buttons"][b] = to_string(st);
  }
  j["goal"] = std::move(g);
  return j;
}

HTAMP_DECL std::string write_scenario(const Scenario& s) { return detail::dump_pretty(scenario_to_json(s)); }

}  // namespace htamp::io
