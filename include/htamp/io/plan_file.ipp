#pragma once
// The definitions of io/plan_file.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/io.cpp).
#include "htamp/io/plan_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <type_traits>

#include "htamp/io/detail/json_reader.hpp"
#include "htamp/io/detail/json_writer.hpp"
#include "htamp/io/scenario_file.hpp"

namespace htamp::io {

HTAMP_DECL nlohmann::ordered_json plan_to_json(const Plan& p) {
  using J = nlohmann::ordered_json;
  auto pose2 = [](const Pose2& q) { return J::array({q.x, q.y, q.yaw}); };
  auto route = [&](const std::vector<Pose2>& r) {
    J a = J::array();
    for (const Pose2& q : r) a.push_back(pose2(q));
    return a;
  };
  auto traj = [](const Trajectory& t) {
    J a = J::array();
    for (const BodyConfiguration& c : t) a.push_back(J{{"base", c.base}, {"joints", c.joints}});
    return a;
  };
  J j;
  j["format"] = plan_format;
  j["scenario"] = p.scenario;
  if (!p.robot.empty()) j["robot"] = p.robot;
  j["solved"] = p.solved;
  if (!p.solved) j["reason"] = p.reason;
  j["strategy"] = p.strategy;
  j["seed"] = p.seed;
  J samples = J::object();
  for (const auto& [k, v] : p.stats.samples) samples[k] = v;
  j["stats"] = {{"planning_time_s", p.stats.planning_time_s},
                {"footstep_time_s", p.stats.footstep_time_s},
                {"plan_length", p.stats.plan_length},
                {"expansions", p.stats.expansions},
                {"samples", samples}};
  if (p.stats.execution_time_s) j["stats"]["execution_time_s"] = *p.stats.execution_time_s;
  if (p.stats.walking_time_s) j["stats"]["walking_time_s"] = *p.stats.walking_time_s;
  if (p.stats.standing_time_s) j["stats"]["standing_time_s"] = *p.stats.standing_time_s;
  if (p.walking_geometry.radius || p.walking_geometry.box) {
    J w = J::object();
    if (p.walking_geometry.radius) w["radius"] = *p.walking_geometry.radius;
    if (p.walking_geometry.box) w["box"] = *p.walking_geometry.box;
    j["walking_geometry"] = w;
  }
  j["joint_names"] = p.joint_names;
  J actions = J::array();
  for (const Action& a : p.actions) {
    J x;
    x["type"] = action_type(a);
    std::visit(
        [&](const auto& v) {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, MoveAction>) {
            x["from"] = pose2(v.from), x["to"] = pose2(v.to), x["route"] = route(v.route);
          } else if constexpr (std::is_same_v<T, MoveHoldingAction>) {
            x["object"] = v.object;
            x["from"] = pose2(v.from), x["to"] = pose2(v.to), x["route"] = route(v.route);
          } else if constexpr (std::is_same_v<T, PickAction>) {
            x["object"] = v.object;
            x["hand"] = to_string(v.hand);
            x["stance"] = pose2(v.stance);
            x["hand_pose"] = v.hand_pose;
            x["grasp"] = v.grasp;
            x["approach"] = traj(v.approach);
            x["depart"] = traj(v.depart);
          } else if constexpr (std::is_same_v<T, PlaceAction>) {
            x["object"] = v.object;
            x["table"] = v.table;
            x["stance"] = pose2(v.stance);
            x["object_pose"] = v.object_pose;
            x["approach"] = traj(v.approach);
            x["depart"] = traj(v.depart);
          } else {
            x["button"] = v.button;
            x["stance"] = pose2(v.stance);
            x["trajectory"] = traj(v.trajectory);
          }
        },
        a);
    actions.push_back(std::move(x));
  }
  j["actions"] = std::move(actions);
  J steps = J::array();
  for (const Footstep& f : p.footsteps)
    steps.push_back(J{{"action", f.action}, {"foot", to_string(f.foot)}, {"pose", pose2(f.pose)}});
  j["footsteps"] = std::move(steps);
  if (p.solved) {
    J fs;
    fs["robot"] = pose2(p.final_state.robot);
    fs["objects"] = J::object();
    for (const auto& [k, o] : p.final_state.objects) fs["objects"][k] = J{{"on", o.on}, {"pose", o.pose}};
    fs["force_fields"] = J::object();
    for (const auto& [k, e] : p.final_state.force_fields) fs["force_fields"][k] = e;
    fs["buttons"] = J::object();
    for (const auto& [k, b] : p.final_state.buttons) fs["buttons"][k] = to_string(b);
    j["final_state"] = std::move(fs);
  }
  return j;
}

HTAMP_DECL std::string write_plan(const Plan& p) {
  std::string text = detail::dump_pretty(plan_to_json(p));
  (void)parse_plan(text, "<write_plan>");
  return text;
}

HTAMP_DECL void save_plan(const Plan& p, const std::string& path) {
  const std::string text = write_plan(p);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "", "cannot open the file for writing");
    out << text;
    out.close();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw InputError(path, "", "error while writing the file");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(path, "", "cannot move the written file into place");
  }
}

}  // namespace htamp::io

namespace htamp::io::detail {

inline Pose2 read_plan_pose2(const Reader& rd, const Json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 3)
    rd.fail(path, "expected a planar pose [x, y, yaw], got " + describe(j));
  // Kept as written (no wrapping): a plan read back must equal the plan written.
  return {rd.number(j[0], path + "[0]"), rd.number(j[1], path + "[1]"), rd.angle(j[2], path + "[2]")};
}

inline void check_quaternion(const Reader& rd, double w, double x, double y, double z,
                             const std::string& path) {
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  if (!(std::abs(n - 1.0) <= 1e-3))
    rd.fail(path, "expected a unit quaternion [qw, qx, qy, qz] (norm " + Json(n).dump() + ")");
}

inline PoseArray read_pose7(const Reader& rd, const Json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 7)
    rd.fail(path, "expected a pose [x, y, z, qw, qx, qy, qz], got " + describe(j));
  PoseArray a{};
  for (std::size_t i = 0; i < 7; ++i) a[i] = rd.number(j[i], Reader::at(path, i));
  check_quaternion(rd, a[3], a[4], a[5], a[6], path);
  return a;
}

inline ObjectPoseArray read_pose4(const Reader& rd, const Json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 4)
    rd.fail(path, "expected an object pose [x, y, z, yaw], got " + describe(j));
  return {rd.number(j[0], path + "[0]"), rd.number(j[1], path + "[1]"), rd.number(j[2], path + "[2]"),
          rd.angle(j[3], path + "[3]")};
}

inline std::vector<Pose2> read_route(const Reader& rd, const Json& j, const std::string& path) {
  rd.array(j, path);
  if (j.empty()) rd.fail(path, "expected a route of at least one planar pose");
  std::vector<Pose2> r;
  for (std::size_t i = 0; i < j.size(); ++i) r.push_back(read_plan_pose2(rd, j[i], Reader::at(path, i)));
  return r;
}

inline Trajectory read_trajectory(const Reader& rd, const Json& j, const std::string& path,
                                  std::size_t n_joints) {
  rd.array(j, path);
  Trajectory t;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = Reader::at(path, i);
    rd.object(j[i], p);
    rd.check_keys(j[i], p, {"base", "joints"});
    BodyConfiguration c;
    c.base = read_pose7(rd, rd.require(j[i], p, "base"), p + ".base");
    const Json& q = rd.array(rd.require(j[i], p, "joints"), p + ".joints");
    if (q.size() != n_joints)
      rd.fail(p + ".joints", "expected " + std::to_string(n_joints) +
                                 " joint positions (one per joint_names entry), got " + describe(q));
    for (std::size_t k = 0; k < q.size(); ++k) c.joints.push_back(rd.angle(q[k], Reader::at(p + ".joints", k)));
    t.push_back(std::move(c));
  }
  return t;
}

inline double read_duration(const Reader& rd, const Json& j, const std::string& path) {
  const double v = rd.number(j, path, 1e9);
  if (v < 0) rd.fail(path, "expected a non-negative duration in seconds, got " + describe(j));
  return v;
}

}  // namespace htamp::io::detail

namespace htamp::io {

HTAMP_DECL Plan parse_plan(std::string_view json_text, const std::string& source_name) {
  using detail::Json;
  using detail::Reader;
  Plan p;
  const Reader rd(source_name, &p.warnings);
  const Json doc = detail::parse_strict(json_text, source_name);
  rd.object(doc, "");
  rd.check_keys(doc, "", {"format", "scenario", "robot", "solved", "strategy", "seed", "stats", "walking_geometry",
                          "joint_names", "actions", "footsteps", "final_state", "reason"});
  const Json& fmt = rd.require(doc, "", "format");
  if (!fmt.is_string() || fmt.get<std::string>() != plan_format)
    rd.fail("format", "expected \"" + std::string(plan_format) + "\", got " + detail::describe(fmt));
  p.scenario = rd.name(rd.require(doc, "", "scenario"), "scenario");
  if (doc.contains("robot")) p.robot = rd.name(doc.at("robot"), "robot");
  p.solved = rd.boolean(rd.require(doc, "", "solved"), "solved");
  static constexpr std::string_view strategies[] = {"deferred", "rrt", "star"};
  p.strategy = std::string(strategies[rd.choice(rd.require(doc, "", "strategy"), "strategy", {"deferred", "rrt", "star"})]);
  p.seed = rd.count(rd.require(doc, "", "seed"), "seed");

  {
    const Json& s = rd.object(rd.require(doc, "", "stats"), "stats");
    rd.check_keys(s, "stats", {"planning_time_s", "footstep_time_s", "plan_length", "expansions", "samples",
                               "execution_time_s", "walking_time_s", "standing_time_s"});
    for (const auto& [key, field] : {std::pair{"execution_time_s", &PlanStats::execution_time_s},
                                     std::pair{"walking_time_s", &PlanStats::walking_time_s},
                                     std::pair{"standing_time_s", &PlanStats::standing_time_s}})
      if (s.contains(key)) p.stats.*field = detail::read_duration(rd, s.at(key), std::string("stats.") + key);
    p.stats.planning_time_s = detail::read_duration(rd, rd.require(s, "stats", "planning_time_s"), "stats.planning_time_s");
    p.stats.footstep_time_s = detail::read_duration(rd, rd.require(s, "stats", "footstep_time_s"), "stats.footstep_time_s");
    p.stats.plan_length = rd.count(rd.require(s, "stats", "plan_length"), "stats.plan_length");
    p.stats.expansions = rd.count(rd.require(s, "stats", "expansions"), "stats.expansions");
    const Json& sm = rd.object(rd.require(s, "stats", "samples"), "stats.samples");
    for (auto it = sm.begin(); it != sm.end(); ++it)
      p.stats.samples[it.key()] = rd.count(*it, "stats.samples." + it.key());
  }

  // What an unsolved plan may omit: everything that describes a solution.
  const bool need = p.solved;
  auto part = [&](const char* key) -> const Json* {
    return need ? &rd.require(doc, "", key) : rd.optional(doc, "", key);
  };

  if (const Json* w = part("walking_geometry")) {
    rd.object(*w, "walking_geometry");
    rd.check_keys(*w, "walking_geometry", {"radius", "box"});
    const Json* r = rd.optional(*w, "walking_geometry", "radius");
    const Json* b = rd.optional(*w, "walking_geometry", "box");
    if (!r == !b) rd.fail("walking_geometry", "expected exactly one of \"radius\" or \"box\"");
    if (r) p.walking_geometry.radius = rd.positive(*r, "walking_geometry.radius");
    if (b)
      p.walking_geometry.box = rd.numbers<2>(*b, "walking_geometry.box", [&rd](const Json& v, const std::string& q) { return rd.positive(v, q); });
  }
  if (const Json* jn = part("joint_names")) {
    rd.array(*jn, "joint_names");
    std::set<std::string> seen;
    for (std::size_t i = 0; i < jn->size(); ++i) {
      p.joint_names.push_back(rd.name((*jn)[i], Reader::at("joint_names", i)));
      if (!seen.insert(p.joint_names.back()).second)
        rd.fail(Reader::at("joint_names", i), "duplicate joint name \"" + p.joint_names.back() + "\"");
    }
  }
  const std::size_t nj = p.joint_names.size();

  if (const Json* as = part("actions")) {
    rd.array(*as, "actions");
    if (!p.solved && !as->empty()) rd.fail("actions", "an unsolved plan has no actions");
    for (std::size_t i = 0; i < as->size(); ++i) {
      const std::string ap = Reader::at("actions", i);
      const Json& a = rd.object((*as)[i], ap);
      const std::size_t type = rd.choice(rd.require(a, ap, "type"), ap + ".type",
                                         {"move", "move_holding", "pick", "place", "press_down", "press_release"});
      auto req = [&](const char* key) -> const Json& { return rd.require(a, ap, key); };
      auto sub = [&](const char* key) { return ap + "." + key; };
      switch (type) {
        case 0:
        case 1: {
          if (type == 0) rd.check_keys(a, ap, {"type", "from", "to", "route"});
          else rd.check_keys(a, ap, {"type", "object", "from", "to", "route"});
          const Pose2 from = detail::read_plan_pose2(rd, req("from"), sub("from"));
          const Pose2 to = detail::read_plan_pose2(rd, req("to"), sub("to"));
          std::vector<Pose2> route = detail::read_route(rd, req("route"), sub("route"));
          if (type == 0) {
            p.actions.push_back(MoveAction{from, to, std::move(route)});
          } else {
            std::string obj = rd.name(req("object"), sub("object"));
            p.actions.push_back(MoveHoldingAction{std::move(obj), from, to, std::move(route)});
          }
          break;
        }
        case 2: {
          rd.check_keys(a, ap, {"type", "object", "hand", "stance", "hand_pose", "grasp", "approach", "depart"});
          PickAction x;
          x.object = rd.name(req("object"), sub("object"));
          x.hand = rd.choice(req("hand"), sub("hand"), {"left", "right"}) == 0 ? Side::left : Side::right;
          x.stance = detail::read_plan_pose2(rd, req("stance"), sub("stance"));
          x.hand_pose = detail::read_pose7(rd, req("hand_pose"), sub("hand_pose"));
          x.grasp = detail::read_pose7(rd, req("grasp"), sub("grasp"));
          x.approach = detail::read_trajectory(rd, req("approach"), sub("approach"), nj);
          x.depart = detail::read_trajectory(rd, req("depart"), sub("depart"), nj);
          p.actions.push_back(std::move(x));
          break;
        }
        case 3: {
          rd.check_keys(a, ap, {"type", "object", "table", "stance", "object_pose", "approach", "depart"});
          PlaceAction x;
          x.object = rd.name(req("object"), sub("object"));
          x.table = rd.name(req("table"), sub("table"));
          x.stance = detail::read_plan_pose2(rd, req("stance"), sub("stance"));
          x.object_pose = detail::read_pose4(rd, req("object_pose"), sub("object_pose"));
          x.approach = detail::read_trajectory(rd, req("approach"), sub("approach"), nj);
          x.depart = detail::read_trajectory(rd, req("depart"), sub("depart"), nj);
          p.actions.push_back(std::move(x));
          break;
        }
        default: {
          rd.check_keys(a, ap, {"type", "button", "stance", "trajectory"});
          std::string button = rd.name(req("button"), sub("button"));
          const Pose2 stance = detail::read_plan_pose2(rd, req("stance"), sub("stance"));
          Trajectory t = detail::read_trajectory(rd, req("trajectory"), sub("trajectory"), nj);
          if (type == 4) p.actions.push_back(PressDownAction{std::move(button), stance, std::move(t)});
          else p.actions.push_back(PressReleaseAction{std::move(button), stance, std::move(t)});
          break;
        }
      }
    }
  }

  if (const Json* fs = part("footsteps")) {
    rd.array(*fs, "footsteps");
    for (std::size_t i = 0; i < fs->size(); ++i) {
      const std::string fp = Reader::at("footsteps", i);
      const Json& f = rd.object((*fs)[i], fp);
      rd.check_keys(f, fp, {"action", "foot", "pose"});
      Footstep s;
      const std::uint64_t ai = rd.count(rd.require(f, fp, "action"), fp + ".action");
      if (ai >= p.actions.size() || !is_move(p.actions[ai]))
        rd.fail(fp + ".action", "expected the index of a move or move_holding action, got " + std::to_string(ai));
      s.action = static_cast<std::size_t>(ai);
      s.foot = rd.choice(rd.require(f, fp, "foot"), fp + ".foot", {"left", "right"}) == 0 ? Side::left : Side::right;
      s.pose = detail::read_plan_pose2(rd, rd.require(f, fp, "pose"), fp + ".pose");
      p.footsteps.push_back(s);
    }
  }

  if (const Json* f = part("final_state")) {
    rd.object(*f, "final_state");
    rd.check_keys(*f, "final_state", {"robot", "objects", "force_fields", "buttons"});
    p.final_state.robot = detail::read_plan_pose2(rd, rd.require(*f, "final_state", "robot"), "final_state.robot");
    const Json& os = rd.object(rd.require(*f, "final_state", "objects"), "final_state.objects");
    for (auto it = os.begin(); it != os.end(); ++it) {
      const std::string op = "final_state.objects." + it.key();
      rd.object(*it, op);
      rd.check_keys(*it, op, {"on", "pose"});
      p.final_state.objects[it.key()] = ObjectState{rd.name(rd.require(*it, op, "on"), op + ".on"),
                                                    detail::read_pose4(rd, rd.require(*it, op, "pose"), op + ".pose")};
    }
    const Json& ff = rd.object(rd.require(*f, "final_state", "force_fields"), "final_state.force_fields");
    for (auto it = ff.begin(); it != ff.end(); ++it)
      p.final_state.force_fields[it.key()] = rd.boolean(*it, "final_state.force_fields." + it.key());
    const Json& bs = rd.object(rd.require(*f, "final_state", "buttons"), "final_state.buttons");
    for (auto it = bs.begin(); it != bs.end(); ++it)
      p.final_state.buttons[it.key()] =
          rd.choice(*it, "final_state.buttons." + it.key(), {"inactive", "active"}) == 0 ? ButtonState::Inactive
                                                                                        : ButtonState::Active;
  }

  if (!p.solved) {
    const Json& r = rd.require(doc, "", "reason");
    p.reason = rd.string(r, "reason");
    if (p.reason.empty()) rd.fail("reason", "expected why the plan is not solved (\"timeout\", \"infeasible\", ...)");
  } else if (rd.optional(doc, "", "reason")) {
    if (!rd.optional(doc, "", "reason")->is_string()) rd.fail("reason", "expected a string");
    p.warnings.push_back(source_name + ": reason: ignored in a solved plan");
  }
  return p;
}

HTAMP_DECL Plan load_plan(const std::string& path) { return parse_plan(read_text_file(path), path); }

}  // namespace htamp::io
