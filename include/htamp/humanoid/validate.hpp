#pragma once
// The independent plan checker behind `htamp-validate`: re-checks an htamp-plan/1 plan against its
// htamp-scenario/1 scenario with the robot's full model and link geometry, in a collision world of
// its own (htamp-validate builds it in FCL with every pair through FCL's narrow phase). Generic over
// the robot (humanoid_robot) and the backend. It calls no planner and trusts nothing the plan says
// about itself: the world state is rebuilt action by action from the scenario (the discrete state by
// the one replay, io::apply_action; the 3-D poses by its own forward kinematics), every
// configuration goes through forward kinematics, every route is sampled densely. docs/validate.md states each
// check and its tolerance.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "htamp/collision/concepts.hpp"
#include "htamp/collision/placed_shape.hpp"
#include "htamp/collision/robot_geometry.hpp"
#include "htamp/constraints/support_polygon.hpp"
#include "htamp/core/angles.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/io/plan.hpp"
#include "htamp/io/replay.hpp"
#include "htamp/io/scenario.hpp"
#include "htamp/kinematics/algorithms.hpp"
#include "htamp/kinematics/floating_base.hpp"
#include "htamp/kinematics/model.hpp"
#include "htamp/humanoid/concepts.hpp"
#include "htamp/humanoid/validation_report.hpp"
#include "htamp/walking/footsteps.hpp"

namespace htamp::humanoid {

namespace detail_validate {

inline std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}
inline std::string pose_text(const Pose2& p) {
  return "[" + fmt(p.x) + ", " + fmt(p.y) + ", " + fmt(p.yaw) + "]";
}
inline Isometry3 iso7(const io::PoseArray& a) {
  return isometry_from_xyz_wxyz(a[0], a[1], a[2], a[3], a[4], a[5], a[6]);
}
inline Isometry3 iso4(const io::ObjectPoseArray& a) { return Pose2{a[0], a[1], a[3]}.to_isometry(a[2]); }
inline double planar_distance(const Pose2& a, const Pose2& b) { return std::hypot(a.x - b.x, a.y - b.y); }
inline double yaw_distance(const Pose2& a, const Pose2& b) { return std::abs(angle_difference(a.yaw, b.yaw)); }
inline Pose2 lerp(const Pose2& a, const Pose2& b, double t) {
  return {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), wrap_angle(a.yaw + t * angle_difference(a.yaw, b.yaw))};
}
/// Largest distance of a point set outside a rectangle (0 when all inside).
inline double outside(const io::Rect2& r, const std::array<Vector2, 4>& pts) {
  double d = 0;
  for (const Vector2& p : pts) d = std::max(d, r.distance(p));
  return d;
}

/// Collects per-configuration (or per-route-pose) findings of one kind and emits one violation
/// per kind for a whole trajectory or route: first and last index, count, worst figure.
struct Aggregate {
  struct Entry {
    std::size_t first = 0, last = 0, count = 0, worst_at = 0;
    double worst = -1;
    std::string worst_detail;
  };
  std::map<Check, Entry> entries;
  void add(Check c, std::size_t index, double amount, std::string detail) {
    auto [it, fresh] = entries.try_emplace(c);
    Entry& e = it->second;
    if (fresh) e.first = index;
    e.last = index;
    ++e.count;
    if (amount > e.worst) {
      e.worst = amount;
      e.worst_at = index;
      e.worst_detail = std::move(detail);
    }
  }
};

/// The checker: one per validate_plan call. Holds the model, the world and the state walked so far.
/// What the validator needs of a backend beyond collision_backend, to name what a shape hits: the
/// pairwise narrow phase and the world's objects (collision::ShapeEngine provides both).
template <class B>
concept naming_backend = collision::collision_backend<B> && requires(const B& b, const collision::PlacedShape& s) {
  { b.narrowphase().intersect(s, s) } -> std::convertible_to<bool>;
  { b.world().objects() };
};

template <humanoid_robot R, naming_backend Backend>
class PlanChecker {
 public:
  PlanChecker(const R& robot, const io::Scenario& s, const io::Plan& p, const ValidateOptions& o, ValidationReport& r,
              const Backend& prototype)
      : humanoid_(robot), s_(s), p_(p), o_(o), r_(r), world_(prototype),
        steps_(o.footsteps ? *o.footsteps : robot.footstep_params()),
        walking_height_(o.walking_height ? *o.walking_height : robot.walking_height()) {}

  void run() {
    if (!check_header()) return;
    if (!load_robot()) return;
    build_world();
    init_state();
    for (std::size_t i = 0; i < p_.actions.size(); ++i) {
      action_ = i;
      std::visit([&](const auto& a) { apply(a); }, p_.actions[i]);
    }
    check_unused_footsteps();
    check_final_state();
    check_goal();
  }

 private:
  // ---- state ---------------------------------------------------------------------------------
  /// An object's 3-D pose and world entry; which table it is on is the replayed state's (state_).
  struct ObjectState {
    Isometry3 world_T_object = Isometry3::Identity();
    Vector3 size = Vector3::Zero();
    collision::ObjectId id{};
  };
  /// A configuration already checked: the next one must follow it closely.
  struct Previous {
    VectorX q;
    Pose2 stance;
    std::string where;
  };

  const R& humanoid_;  ///< the robot checked against
  const io::Scenario& s_;
  const io::Plan& p_;
  const ValidateOptions& o_;
  ValidationReport& r_;
  std::optional<std::size_t> action_;

  kin::Model model_;
  kin::Data data_;
  collision::RobotGeometry geometry_;
  Backend world_;
  walking::FootstepParams steps_;
  double walking_height_ = 0;
  Index l_sole_ = 0, r_sole_ = 0, palm_ = 0;
  std::vector<Index> hand_frames_;       ///< frames the held object may touch
  std::vector<Index> column_q_;          ///< q index per joint_names entry (-1: unknown)

  // The discrete state (where the robot stands, what is held, which table each object is on, the
  // buttons and fields), advanced by the one replay of a plan (io::apply_action). The 3-D poses are
  // the checker's own: an object in the hand is where forward kinematics puts the palm.
  io::WorldState state_;
  std::map<std::string, ObjectState> objects_;
  Isometry3 palm_T_held_ = Isometry3::Identity();
  std::map<std::string, collision::ObjectId> field_ids_;
  std::optional<Previous> previous_;
  bool moved_since_previous_ = false;

  void add(Check c, std::string where, std::string detail, double amount = 0) {
    r_.violations.push_back({c, action_, std::move(where), std::move(detail), amount});
  }

  /// The state after the action being checked, by the one replay (io::apply_action). What the
  /// replay refuses (a pick while holding, a place of what is not held, a name the scenario does
  /// not have) is an action_sequence violation, and nullopt: the state stays as it was.
  std::optional<io::WorldState> replayed() {
    io::WorldState out = state_;
    try {
      io::apply_action(s_, out, p_.actions[*action_], *action_);
    } catch (const io::InputError& e) {
      const std::string prefix = "actions[" + std::to_string(*action_) + "].";
      const std::string& path = e.path();
      add(Check::action_sequence, path.rfind(prefix, 0) == 0 ? path.substr(prefix.size()) : path, e.detail());
      return std::nullopt;
    }
    return out;
  }

  // ---- plan header and robot -----------------------------------------------------------------
  bool check_header() {
    if (p_.scenario != s_.name)
      add(Check::scenario_name, "scenario", "plan is for scenario \"" + p_.scenario + "\", not \"" + s_.name + "\"");
    if (p_.solved && !p_.walking_geometry.radius && !p_.walking_geometry.box)
      add(Check::plan_format, "walking_geometry", "a solved plan needs a walking geometry (radius or box)");
    return true;
  }

  bool load_robot() {
    if (!p_.robot.empty() && p_.robot != humanoid_.name()) {
      add(Check::robot_model, "robot", "plan is for robot \"" + p_.robot + "\", checked against \"" +
                                           std::string(humanoid_.name()) + "\"");
      return false;
    }
    // A copy of the robot's model and geometry (with the pairs it allows to touch): the checker's
    // world is its own.
    model_ = humanoid_.model;
    data_ = kin::Data(model_);
    l_sole_ = humanoid_.sole_frame(Side::left);
    r_sole_ = humanoid_.sole_frame(Side::right);
    palm_ = humanoid_.palm(s_.robot.hand);
    // The held object may touch the hand's body (palm, fingers) and the wrist body it hangs from.
    const kin::JointId hand_body = model_.frame(palm_).parent;
    for (Index f = 0; f < model_.nframes(); ++f) {
      const kin::JointId b = model_.frame(f).parent;
      if (b == hand_body || b == model_.joint(hand_body).parent) hand_frames_.push_back(f);
    }
    geometry_ = humanoid_.geometry;
    world_.set_robot_geometry(geometry_);

    column_q_.assign(p_.joint_names.size(), -1);
    for (std::size_t k = 0; k < p_.joint_names.size(); ++k) {
      const std::string& n = p_.joint_names[k];
      if (model_.has_joint(n) && model_.joint_id(n) != 0) {
        column_q_[k] = model_.idx_q(n);
      } else {
        add(Check::joint_names, "joint_names[" + std::to_string(k) + "]",
            "\"" + n + "\" is not a joint of the " + std::string(humanoid_.name()) + " model; its column is ignored");
      }
    }
    return true;
  }

  // ---- world ---------------------------------------------------------------------------------
  static Isometry3 box_on_floor(const Vector3& size, const Pose2& pose) { return pose.to_isometry(size.z() / 2); }

  void build_world() {
    for (const auto& b : s_.obstacles) world_.add_object("obstacle " + b.name, collision::Box{b.size}, box_on_floor(b.size, b.pose));
    for (const auto& t : s_.tables) world_.add_object("table " + t.name, collision::Box{t.size}, box_on_floor(t.size, t.pose));
    for (const auto& f : s_.force_fields)
      field_ids_[f.name] = world_.add_object("force field " + f.name, collision::Box{f.size}, box_on_floor(f.size, f.pose));
    for (const auto& ob : s_.objects) {
      ObjectState st;
        st.size = ob.size;
      if (const io::TableSpec* t = s_.find_table(ob.on)) st.world_T_object = io::object_world_pose(*t, ob);
      st.id = world_.add_object("object " + ob.name, collision::Box{ob.size}, st.world_T_object);
      objects_[ob.name] = st;
    }
  }

  void init_state() {
    state_ = io::initial_state(s_);
    // The robot starts walk-ready at its start pose: the posture its walking volume is derived
    // from and every walk is made in.
    VectorX q = o_.start_posture ? *o_.start_posture : humanoid_.walk_ready_q;
    HTAMP_CHECK(q.size() == model_.nq(), "validate_plan: start_posture has the wrong size");
    kin::set_base_placement(q, state_.robot.to_isometry() * kin::base_placement(q));
    previous_ = Previous{q, state_.robot, "the start (walk-ready)"};
  }

  /// Puts the world as the state has it. `extra_disabled`: an object left out (it is at the hand).
  void sync_world(const std::string* extra_disabled = nullptr, bool fields_either = false,
                  const std::map<std::string, bool>* fields_after = nullptr) {
    for (auto& [name, o] : objects_) {
      world_.set_object_pose(o.id, o.world_T_object);
      const bool out = (state_.held && *state_.held == name) || (extra_disabled && *extra_disabled == name);
      world_.set_object_enabled(o.id, !out);
    }
    for (auto& [name, id] : field_ids_) {
      bool on = state_.force_fields.at(name);
      if (fields_either && fields_after) on = on || fields_after->at(name);
      world_.set_object_enabled(id, on);
    }
    if (state_.held) {
      const ObjectState& o = objects_.at(*state_.held);
      world_.attach_object({collision::Box{shrunk(o.size)}, palm_, palm_T_held_, hand_frames_});
    } else {
      world_.detach_object();
    }
  }

  Vector3 shrunk(const Vector3& size) const {
    return (size - Vector3::Constant(2 * o_.contact_shrink)).cwiseMax(1e-6);
  }

  /// Names of the enabled world objects a placed shape intersects.
  std::string hits_of(const collision::PlacedShape& q) const {
    std::string out;
    for (const collision::WorldObject& w : world_.world().objects()) {
      if (!w.enabled) continue;
      const collision::PlacedShape o = collision::place(w.shape, w.world_T_object);
      if (collision::overlaps(q.aabb, o.aabb) && world_.narrowphase().intersect(q, o)) out += (out.empty() ? "" : ", ") + w.name;
    }
    return out.empty() ? "?" : out;
  }

  // ---- configurations ------------------------------------------------------------------------
  VectorX configuration(const io::BodyConfiguration& c) const {
    VectorX q = VectorX::Zero(model_.nq());
    kin::set_base_placement(q, iso7(c.base));
    for (std::size_t k = 0; k < column_q_.size() && k < c.joints.size(); ++k)
      if (column_q_[k] >= 0) q[column_q_[k]] = c.joints[k];
    return q;
  }
  std::string joint_name_of_q(Index qi) const {
    for (kin::JointId j = 1; j < model_.njoints(); ++j)
      if (model_.joint(j).idx_q == qi) return model_.joint(j).name;
    return "q[" + std::to_string(qi) + "]";
  }

  /// How a trajectory's collision tests treat the manipulated object.
  struct Contact {
    const std::string* object = nullptr;  ///< resting object the hand touches (pick in, place out)
    Isometry3 world_T_palm = Isometry3::Identity();  ///< the palm at the grasp of that object
  };

  /// Checks one configuration (limits, soles, balance, collisions) into `agg` under index k.
  void check_configuration(const VectorX& q, const Pose2& stance, std::size_t k, const Contact& contact,
                           Aggregate& agg) {
    ++r_.configurations;
    // Joint limits.
    double worst = 0;
    Index worst_q = -1;
    for (Index i = 7; i < model_.nq(); ++i) {
      const double v = std::max(model_.lower_limits()[i] - q[i], q[i] - model_.upper_limits()[i]);
      if (v > worst) worst = v, worst_q = i;
    }
    if (!q.allFinite()) {
      agg.add(Check::joint_limits, k, 1e300, "non-finite configuration");
      return;
    }
    if (worst > o_.joint_limit_slack)
      agg.add(Check::joint_limits, k, worst, "joint " + joint_name_of_q(worst_q) + " out of its limits by " + fmt(worst) + " rad");

    kin::forward_kinematics(model_, data_, q);
    // Soles: flat on the floor at stance * (0, +-w/2, 0).
    const double half_w = 0.5 * steps_.stance_width;
    for (int side = 0; side < 2; ++side) {
      const Isometry3& T = data_.world_T_frame[static_cast<std::size_t>(side == 0 ? l_sole_ : r_sole_)];
      const Pose2 want = stance * Pose2{0.0, side == 0 ? half_w : -half_w, 0.0};
      const Pose2 got = planar_of(T);
      const double dz = std::abs(T.translation().z());
      const double tilt = std::acos(std::clamp(T.linear()(2, 2), -1.0, 1.0));
      const double dp = planar_distance(got, want), da = yaw_distance(got, want);
      const char* name = side == 0 ? "left sole" : "right sole";
      if (dz > o_.sole_height)
        agg.add(Check::sole_pose, k, dz, std::string(name) + " " + fmt(dz) + " m off the floor");
      if (tilt > o_.sole_tilt)
        agg.add(Check::sole_pose, k, tilt, std::string(name) + " tilted " + fmt(tilt) + " rad from flat");
      if (dp > o_.stance_position)
        agg.add(Check::sole_pose, k, dp, std::string(name) + " " + fmt(dp) + " m from where stance " + pose_text(stance) + " puts it");
      if (da > o_.stance_angle)
        agg.add(Check::sole_pose, k, da, std::string(name) + " heading " + fmt(da) + " rad off the stance's");
    }
    // Balance: the CoM's ground projection inside the polygon of both soles as they are.
    {
      const Vector3 com = kin::center_of_mass(model_, data_);
      const constraints::SupportPolygon poly = constraints::support_polygon(
          data_.world_T_frame[static_cast<std::size_t>(l_sole_)], humanoid_.sole_rectangle(Side::left),
          data_.world_T_frame[static_cast<std::size_t>(r_sole_)], humanoid_.sole_rectangle(Side::right));
      const double d = poly.size >= 3 ? constraints::signed_distance(poly, com.head<2>()).distance
                                      : std::numeric_limits<double>::infinity();
      if (!(d <= -o_.com_margin))
        agg.add(Check::balance, k, d + o_.com_margin,
                "centre of mass " + fmt(d) + " m " + (d > 0 ? "outside" : "inside") + " the support polygon (margin " + fmt(o_.com_margin) + " m)");
    }
    // Collisions against the world as it is at this step.
    const std::span<const Isometry3> frames(data_.world_T_frame);
    if (world_.robot_hits_world(frames)) agg.add(Check::world_collision, k, 0, robot_world_contacts(frames));
    if (world_.robot_hits_self(frames)) agg.add(Check::self_collision, k, 0, self_contacts(frames));
    if (world_.held_hits_world(frames)) {
      const collision::HeldObject& h = *world_.held_object();
      agg.add(Check::held_collision, k, 0,
              "held \"" + *state_.held + "\" hits " + hits_of(collision::place(h.shape, frames[static_cast<std::size_t>(palm_)] * h.frame_T_object)));
    }
    if (world_.held_hits_robot(frames)) agg.add(Check::held_collision, k, 0, "held \"" + *state_.held + "\" hits the robot's " + held_robot_contacts(frames));
    if (contact.object) {
      const ObjectState& o = objects_.at(*contact.object);
      const collision::PlacedShape box = collision::place(collision::Box{shrunk(o.size)}, o.world_T_object);
      const double reach = (frames[static_cast<std::size_t>(palm_)].translation() - contact.world_T_palm.translation()).norm();
      const std::string links = links_hitting(frames, box, reach <= o_.contact_reach);
      if (!links.empty()) agg.add(Check::held_collision, k, 0, "\"" + *contact.object + "\" (at the hand) hits the robot's " + links);
    }
  }

  /// Link names (all or, with skip_hand, those not on the hand) whose shapes intersect `q`.
  std::string links_hitting(std::span<const Isometry3> frames, const collision::PlacedShape& q, bool skip_hand) const {
    std::string out;
    for (const collision::LinkGeometry& l : geometry_.links) {
      if (skip_hand && std::find(hand_frames_.begin(), hand_frames_.end(), l.frame) != hand_frames_.end()) continue;
      const collision::PlacedShape ls = collision::place(l.shape, frames[static_cast<std::size_t>(l.frame)] * l.frame_T_shape);
      if (collision::overlaps(q.aabb, ls.aabb) && world_.narrowphase().intersect(q, ls)) out += (out.empty() ? "" : ", ") + l.name;
    }
    return out;
  }
  std::string robot_world_contacts(std::span<const Isometry3> frames) const {
    for (const collision::LinkGeometry& l : geometry_.links) {
      const collision::PlacedShape ls = collision::place(l.shape, frames[static_cast<std::size_t>(l.frame)] * l.frame_T_shape);
      if (world_.shape_hits_world(l.shape, frames[static_cast<std::size_t>(l.frame)] * l.frame_T_shape))
        return "link " + l.name + " hits " + hits_of(ls);
    }
    return "a link hits the world";
  }
  std::string self_contacts(std::span<const Isometry3> frames) const {
    for (std::size_t i = 0; i < geometry_.links.size(); ++i)
      for (std::size_t j = i + 1; j < geometry_.links.size(); ++j) {
        const auto& a = geometry_.links[i];
        const auto& b = geometry_.links[j];
        if (geometry_.allowed.allowed(a.frame, b.frame)) continue;
        const auto pa = collision::place(a.shape, frames[static_cast<std::size_t>(a.frame)] * a.frame_T_shape);
        const auto pb = collision::place(b.shape, frames[static_cast<std::size_t>(b.frame)] * b.frame_T_shape);
        if (collision::overlaps(pa.aabb, pb.aabb) && world_.narrowphase().intersect(pa, pb)) return "links " + a.name + " and " + b.name + " intersect";
      }
    return "two links intersect";
  }
  std::string held_robot_contacts(std::span<const Isometry3> frames) const {
    const collision::HeldObject& h = *world_.held_object();
    return links_hitting(frames, collision::place(h.shape, frames[static_cast<std::size_t>(palm_)] * h.frame_T_object), true);
  }

  /// The step from the previous configuration to q: every joint and the pelvis (relative to the
  /// stance, so a walk in between does not count) within the limits.
  void check_gap(const VectorX& q, const Pose2& stance, const std::string& where) {
    if (!previous_) return;
    const Previous& pr = *previous_;
    double dj = 0;
    Index wj = -1;
    for (Index i = 7; i < model_.nq(); ++i)
      if (std::abs(q[i] - pr.q[i]) > dj) dj = std::abs(q[i] - pr.q[i]), wj = i;
    const Isometry3 a = pr.stance.to_isometry().inverse() * kin::base_placement(pr.q);
    const Isometry3 b = stance.to_isometry().inverse() * kin::base_placement(q);
    const PoseDistance d = pose_distance(a, b);
    const std::string across = moved_since_previous_ ? " (across the walk: the posture must not change)" : "";
    if (dj > o_.max_joint_step)
      add(Check::configuration_gap, where,
          "joint " + joint_name_of_q(wj) + " changes by " + fmt(dj) + " rad from " + pr.where + " (limit " + fmt(o_.max_joint_step) + ")" + across, dj);
    if (d.position > o_.max_base_step || d.angle > o_.max_base_turn)
      add(Check::configuration_gap, where,
          "pelvis moves " + fmt(d.position) + " m / " + fmt(d.angle) + " rad from " + pr.where + " (limits " + fmt(o_.max_base_step) + " m / " + fmt(o_.max_base_turn) + " rad)" + across,
          std::max(d.position, d.angle));
  }

  void emit(const Aggregate& agg, const std::string& name) {
    for (const auto& [c, e] : agg.entries) {
      std::string where = name + "[" + std::to_string(e.first) + (e.last != e.first ? ".." + std::to_string(e.last) : "") + "]";
      std::string detail = e.worst_detail;
      if (e.count > 1) detail += " (worst of " + std::to_string(e.count) + ", at " + name + "[" + std::to_string(e.worst_at) + "])";
      add(c, std::move(where), std::move(detail), std::max(e.worst, 0.0));
    }
  }

  /// Checks a standing trajectory configuration by configuration and its steps; returns the
  /// configurations (model q) for the action's own checks.
  std::vector<VectorX> check_trajectory(const io::Trajectory& t, const std::string& name, const Contact& contact) {
    std::vector<VectorX> qs;
    Aggregate agg;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const std::string where = name + "[" + std::to_string(k) + "]";
      VectorX q = configuration(t[k]);
      check_gap(q, state_.robot, where);
      check_configuration(q, state_.robot, k, contact, agg);
      previous_ = Previous{q, state_.robot, where};
      moved_since_previous_ = false;
      qs.push_back(std::move(q));
    }
    emit(agg, name);
    return qs;
  }

  Isometry3 palm_at(const VectorX& q) {
    kin::forward_kinematics(model_, data_, q);
    return data_.world_T_frame[static_cast<std::size_t>(palm_)];
  }

  void check_stance(const Pose2& stance) {
    const double dp = planar_distance(stance, state_.robot), da = yaw_distance(stance, state_.robot);
    if (dp > o_.endpoint || da > o_.endpoint)
      add(Check::stance, "stance", "stance " + pose_text(stance) + " is not where the robot stands " + pose_text(state_.robot) +
                                       " (" + fmt(dp) + " m, " + fmt(da) + " rad)", std::max(dp, da));
    state_.robot = stance;
  }

  // ---- actions -------------------------------------------------------------------------------
  void apply(const io::MoveAction& m) {
    if (state_.held) add(Check::action_sequence, "type", "\"move\" while holding \"" + *state_.held + "\" (that is a move_holding)");
    walk(m.from, m.to, m.route);
  }
  void apply(const io::MoveHoldingAction& m) { walk(m.from, m.to, m.route); }

  void walk(const Pose2& from, const Pose2& to, const std::vector<Pose2>& route) {
    auto ends = [&](const Pose2& a, const Pose2& b, const std::string& where, const std::string& what) {
      const double d = std::max(planar_distance(a, b), yaw_distance(a, b));
      if (d > o_.endpoint) add(Check::route_endpoints, where, what + " (" + pose_text(a) + " vs " + pose_text(b) + ")", d);
    };
    ends(from, state_.robot, "from", "does not start where the robot stands");
    if (!route.empty()) {
      ends(route.front(), from, "route[0]", "route does not start at from");
      ends(route.back(), to, "route[" + std::to_string(route.size() - 1) + "]", "route does not end at to");
    }
    check_route(route);
    check_footsteps(from, to);
    // A walk the replay refuses (holding another object) still ends where its route does.
    if (auto out = replayed()) state_ = std::move(*out);
    else state_.robot = to;
    moved_since_previous_ = true;
    if (state_.held) objects_.at(*state_.held).world_T_object = held_pose_at(to);
  }

  /// The held object's world pose when the robot stands at `stance` in the last checked posture.
  Isometry3 held_pose_at(const Pose2& stance) {
    const Isometry3 palm = palm_at(previous_->q);
    return stance.to_isometry() * previous_->stance.to_isometry().inverse() * palm * palm_T_held_;
  }

  void check_route(const std::vector<Pose2>& route) {
    sync_world();
    world_.detach_object();
    const double h = walking_height_;
    collision::Shape shape;
    if (p_.walking_geometry.box) shape = collision::Box{Vector3((*p_.walking_geometry.box)[0], (*p_.walking_geometry.box)[1], h)};
    else if (p_.walking_geometry.radius) shape = collision::Cylinder{*p_.walking_geometry.radius, h};
    else return;
    const io::Rect2 room{Pose2{0.5 * (s_.room.min.x() + s_.room.max.x()), 0.5 * (s_.room.min.y() + s_.room.max.y()), 0.0},
                         0.5 * (s_.room.max - s_.room.min), 0.0};
    // The carried object rides with the base in the posture the robot walks in (the last checked
    // configuration; the gap check makes the first one after the walk agree with it).
    std::optional<std::pair<collision::Box, Isometry3>> carried;
    if (state_.held && previous_) {
      const Isometry3 base_T_obj = previous_->stance.to_isometry().inverse() * palm_at(previous_->q) * palm_T_held_;
      carried = std::pair{collision::Box{objects_.at(*state_.held).size}, base_T_obj};
    }
    Aggregate agg;
    std::size_t n = 0;
    const auto check_pose = [&](const Pose2& b, std::size_t seg) {
      ++r_.route_poses;
      ++n;
      // Inside the room.
      double out = 0;
      if (const auto* bx = std::get_if<collision::Box>(&shape)) {
        out = outside(room, io::footprint(bx->size, b).corners());
      } else {
        const double rad = std::get<collision::Cylinder>(shape).radius;
        out = std::max({s_.room.min.x() - (b.x - rad), (b.x + rad) - s_.room.max.x(), s_.room.min.y() - (b.y - rad),
                        (b.y + rad) - s_.room.max.y(), 0.0});
      }
      if (out > 1e-9) agg.add(Check::route_room, seg, out, "walking geometry at " + pose_text(b) + " leaves the room by " + fmt(out) + " m");
      const Isometry3 T = b.to_isometry(h / 2);
      if (world_.shape_hits_world(shape, T))
        agg.add(Check::route_collision, seg, 0, "walking geometry at " + pose_text(b) + " hits " + hits_of(collision::place(shape, T)));
      if (carried) {
        const Isometry3 Tc = b.to_isometry() * carried->second;
        if (world_.shape_hits_world(carried->first, Tc))
          agg.add(Check::route_collision, seg, 0, "carried \"" + *state_.held + "\" at " + pose_text(b) + " hits " + hits_of(collision::place(carried->first, Tc)));
      }
    };
    if (!route.empty()) check_pose(route.front(), 0);
    for (std::size_t i = 1; i < route.size(); ++i) {
      const Pose2 a = route[i - 1], b = route[i];
      const int steps = std::max(1, static_cast<int>(std::ceil(std::max(planar_distance(a, b) / o_.route_step,
                                                                        yaw_distance(a, b) / o_.route_turn))));
      for (int j = 1; j <= steps; ++j) check_pose(lerp(a, b, static_cast<double>(j) / steps), i - 1);
    }
    emit(agg, "route segment");
  }

  void check_footsteps(const Pose2& from, const Pose2& to) {
    using walking::Foot;
    std::vector<std::size_t> idx;
    for (std::size_t k = 0; k < p_.footsteps.size(); ++k)
      if (p_.footsteps[k].action == *action_) idx.push_back(k);
    const walking::FootstepParams& fp = steps_;
    Pose2 feet[2] = {walking::foot_pose(fp, Foot::left, from), walking::foot_pose(fp, Foot::right, from)};
    const bool walks = planar_distance(from, to) > o_.squared_up || yaw_distance(from, to) > o_.squared_up;
    if (idx.empty()) {
      if (walks) add(Check::footstep_sequence, "footsteps", "the move walks " + fmt(planar_distance(from, to)) + " m but has no footsteps");
      return;
    }
    const io::Rect2 room{Pose2{0.5 * (s_.room.min.x() + s_.room.max.x()), 0.5 * (s_.room.min.y() + s_.room.max.y()), 0.0},
                         0.5 * (s_.room.max - s_.room.min), 0.0};
    std::optional<Foot> last;
    for (std::size_t k : idx) {
      ++r_.footsteps;
      const io::Footstep& f = p_.footsteps[k];
      const std::string where = "footsteps[" + std::to_string(k) + "]";
      const Foot foot = f.foot;
      const Foot other = foot == Foot::left ? Foot::right : Foot::left;
      if (last && *last == foot) add(Check::footstep_sequence, where, std::string("feet do not alternate (two ") + walking::foot_name(foot) + " steps)");
      const walking::Footstep stance{other, feet[other == Foot::left ? 0 : 1]};
      const walking::Footstep swing{foot, f.pose};
      if (std::string why = walking::check_step(fp, stance, swing); !why.empty() && why != "feet do not alternate")
        add(Check::footstep_step, where, why + " (" + walking::foot_name(foot) + " at " + pose_text(f.pose) + ", other foot at " + pose_text(stance.pose) + ")");
      // The sole rectangle on the floor.
      const walking::SoleBox sb = walking::sole_box(fp, foot);
      const io::Rect2 sole{walking::sole_box_pose(fp, foot, f.pose), Vector2(sb.hx, sb.hy), 0.0};
      if (const double out = outside(room, sole.corners()); out > 1e-9)
        add(Check::footstep_room, where, "sole rectangle leaves the room by " + fmt(out) + " m", out);
      std::string hit;
      for (const auto& b : s_.obstacles) if (io::overlaps(sole, io::footprint(b), 1e-9)) hit += " obstacle " + b.name;
      for (const auto& b : s_.tables) if (io::overlaps(sole, io::footprint(b), 1e-9)) hit += " table " + b.name;
      for (const auto& b : s_.force_fields)
        if (state_.force_fields.at(b.name) && io::overlaps(sole, io::footprint(b), 1e-9)) hit += " force field " + b.name;
      if (!hit.empty()) add(Check::footstep_collision, where, "sole rectangle at " + pose_text(f.pose) + " overlaps" + hit);
      feet[foot == Foot::left ? 0 : 1] = f.pose;
      last = foot;
    }
    for (int side = 0; side < 2; ++side) {
      const Pose2 want = walking::foot_pose(fp, side == 0 ? Foot::left : Foot::right, to);
      const double d = std::max(planar_distance(feet[side], want), yaw_distance(feet[side], want));
      if (d > o_.squared_up)
        add(Check::footstep_squared_up, "footsteps", std::string(side == 0 ? "left" : "right") + " foot ends at " + pose_text(feet[side]) +
                                                         ", " + fmt(d) + " from squared up at " + pose_text(want), d);
    }
  }

  void check_unused_footsteps() {
    action_.reset();
    for (std::size_t k = 0; k < p_.footsteps.size(); ++k)
      if (p_.footsteps[k].action >= p_.actions.size() || !io::is_move(p_.actions[p_.footsteps[k].action]))
        add(Check::footstep_sequence, "footsteps[" + std::to_string(k) + "]", "belongs to no move");
  }

  bool hand_matches(io::Side hand) {
    if (hand == s_.robot.hand) return true;
    add(Check::action_sequence, "hand", std::string("uses the ") + std::string(io::to_string(hand)) + " hand; the scenario manipulates with the " +
                                            std::string(io::to_string(s_.robot.hand)));
    return false;
  }

  void apply(const io::PickAction& a) {
    check_stance(a.stance);
    hand_matches(a.hand);
    std::optional<io::WorldState> out = replayed();
    if (!out) return;
    const auto it = objects_.find(a.object);
    // In: the object rests where it is; the hand may touch it, nothing else may.
    sync_world(&a.object);
    const Isometry3 hand = iso7(a.hand_pose);
    const std::vector<VectorX> in = check_trajectory(a.approach, "approach", Contact{&a.object, hand});
    if (in.empty()) add(Check::trajectory_empty, "approach", "a pick needs its approach (the last configuration grasps)");
    if (!in.empty()) {
      const PoseDistance d = pose_distance(palm_at(in.back()), hand);
      if (d.position > o_.hand_position || d.angle > o_.hand_angle)
        add(Check::hand_pose, "approach[" + std::to_string(in.size() - 1) + "]",
            "palm " + fmt(d.position) + " m / " + fmt(d.angle) + " rad from hand_pose", std::max(d.position, d.angle));
    }
    const Isometry3 grasp = iso7(a.grasp);
    const PoseDistance g = pose_distance(hand * grasp, it->second.world_T_object);
    if (g.position > o_.object_position || g.angle > o_.object_angle)
      add(Check::grasp_object, "grasp", "hand_pose * grasp is " + fmt(g.position) + " m / " + fmt(g.angle) + " rad from where \"" + a.object + "\" is",
          std::max(g.position, g.angle));
    // Out: held at the palm by the plan's grasp.
    state_ = std::move(*out);
    palm_T_held_ = grasp;
    sync_world();
    check_trajectory(a.depart, "depart", {});
    if (!previous_) return;
    it->second.world_T_object = palm_at(previous_->q) * palm_T_held_;
  }

  void apply(const io::PlaceAction& a) {
    check_stance(a.stance);
    std::optional<io::WorldState> out = replayed();
    if (!out) return;
    const io::TableSpec* table = s_.find_table(a.table);
    ObjectState& ob = objects_.at(a.object);
    sync_world();
    const std::vector<VectorX> in = check_trajectory(a.approach, "approach", {});
    if (in.empty()) add(Check::trajectory_empty, "approach", "a place needs its approach (the last configuration releases)");
    const Isometry3 target = iso4(a.object_pose);
    if (!in.empty()) {
      const PoseDistance d = pose_distance(palm_at(in.back()) * palm_T_held_, target);
      if (d.position > o_.object_position || d.angle > o_.object_angle)
        add(Check::place_pose, "approach[" + std::to_string(in.size() - 1) + "]",
            "palm * grasp puts \"" + a.object + "\" " + fmt(d.position) + " m / " + fmt(d.angle) + " rad from object_pose", std::max(d.position, d.angle));
    }
    // Resting on the top, fully supported, clear of the other objects.
    const double dz = std::abs(a.object_pose[2] - (table->size.z() + ob.size.z() / 2));
    if (dz > o_.object_position)
      add(Check::place_pose, "object_pose", "centre height " + fmt(a.object_pose[2]) + " is " + fmt(dz) + " m from resting on table " + a.table, dz);
    const Pose2 planar{a.object_pose[0], a.object_pose[1], a.object_pose[3]};
    const io::Rect2 fp = io::footprint(ob.size, planar);
    if (const double over = outside(io::table_top(*table), fp.corners()); over > 1e-9)
      add(Check::place_support, "object_pose", "footprint overhangs table " + a.table + " by " + fmt(over) + " m", over);
    for (const auto& [name, other] : objects_) {
      if (name == a.object || state_.objects.at(name).on != a.table) continue;
      if (io::overlaps(fp, io::footprint(other.size, planar_of(other.world_T_object)), 1e-6))
        add(Check::place_overlap, "object_pose", "overlaps \"" + name + "\" on table " + a.table);
    }
    state_ = std::move(*out);
    ob.world_T_object = target;
    sync_world(&a.object);
    const collision::PlacedShape box = collision::place(collision::Box{shrunk(ob.size)}, target);
    if (world_.shape_hits_world(collision::Box{shrunk(ob.size)}, target))
      add(Check::place_overlap, "object_pose", "\"" + a.object + "\" at object_pose hits " + hits_of(box));
    // Out: the object rests at its new pose, the hand may touch it while leaving.
    check_trajectory(a.depart, "depart", Contact{&a.object, target * palm_T_held_.inverse()});
  }

  template <class Press>
  void press(const Press& a, io::ButtonState to) {
    check_stance(a.stance);
    std::optional<io::WorldState> out = replayed();
    if (!out) return;
    const io::ButtonSpec* b = s_.find_button(a.button);
    if (state_.held) add(Check::action_sequence, "button", "presses \"" + a.button + "\" holding \"" + *state_.held + "\" (the hand must be empty)");
    if (state_.buttons.at(a.button) == to)
      add(Check::action_sequence, "button", "\"" + a.button + "\" is already " + std::string(io::to_string(to)));
    // The switch happens somewhere along the press: a field on before or after is on throughout.
    sync_world(nullptr, true, &out->force_fields);
    const std::vector<VectorX> qs = check_trajectory(a.trajectory, "trajectory", {});
    if (qs.empty()) {
      add(Check::trajectory_empty, "trajectory", "a press needs its trajectory");
    } else {
      double best = std::numeric_limits<double>::infinity();
      std::size_t at = 0;
      for (std::size_t k = 0; k < qs.size(); ++k) {
        const double d = (palm_at(qs[k]).translation() - b->position).norm();
        if (d < best) best = d, at = k;
      }
      if (best > o_.press_distance)
        add(Check::press, "trajectory[" + std::to_string(at) + "]",
            "palm never reaches the press point of \"" + a.button + "\": closest " + fmt(best) + " m (limit " + fmt(o_.press_distance) + ")", best);
    }
    state_ = std::move(*out);
  }
  void apply(const io::PressDownAction& a) { press(a, io::ButtonState::Active); }
  void apply(const io::PressReleaseAction& a) { press(a, io::ButtonState::Inactive); }

  // ---- the end -------------------------------------------------------------------------------
  void check_final_state() {
    if (!p_.solved) return;
    const io::FinalState& f = p_.final_state;
    const double tol = o_.final_state_tolerance;
    const auto fs = [&](const std::string& where, const std::string& what, double amount = 0) {
      add(Check::final_state, where, what, amount);
    };
    if (const double d = std::max(planar_distance(f.robot, state_.robot), yaw_distance(f.robot, state_.robot)); d > tol)
      fs("final_state.robot", "robot ends at " + pose_text(state_.robot) + ", final_state says " + pose_text(f.robot), d);
    for (const auto& [name, o] : objects_) {
      auto it = f.objects.find(name);
      const std::string& on = state_.objects.at(name).on;
      if (on.empty()) {
        if (it != f.objects.end()) fs("final_state.objects." + name, "\"" + name + "\" is still in the hand");
        continue;
      }
      if (it == f.objects.end()) {
        fs("final_state.objects", "\"" + name + "\" missing");
        continue;
      }
      if (it->second.on != on) fs("final_state.objects." + name + ".on", "\"" + name + "\" is on " + on + ", not " + it->second.on);
      const Pose2 pl = planar_of(o.world_T_object);
      const std::array<double, 4> want{pl.x, pl.y, o.world_T_object.translation().z(), pl.yaw};
      double d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(want[k] - it->second.pose[k]));
      d = std::max(d, std::abs(angle_difference(want[3], it->second.pose[3])));
      if (d > tol) fs("final_state.objects." + name + ".pose", "\"" + name + "\" ends " + fmt(d) + " from the pose given", d);
    }
    for (const auto& [name, _] : f.objects)
      if (!objects_.count(name)) fs("final_state.objects." + name, "no object \"" + name + "\" in the scenario");
    for (const auto& [name, on] : state_.force_fields) {
      auto it = f.force_fields.find(name);
      if (it == f.force_fields.end()) fs("final_state.force_fields", "\"" + name + "\" missing");
      else if (it->second != on) fs("final_state.force_fields." + name, std::string("\"") + name + "\" ends " + (on ? "enabled" : "disabled"));
    }
    for (const auto& [name, _] : f.force_fields)
      if (!state_.force_fields.count(name)) fs("final_state.force_fields." + name, "no force field \"" + name + "\" in the scenario");
    for (const auto& [name, st] : state_.buttons) {
      auto it = f.buttons.find(name);
      if (it == f.buttons.end()) fs("final_state.buttons", "\"" + name + "\" missing");
      else if (it->second != st) fs("final_state.buttons." + name, "\"" + name + "\" ends " + std::string(io::to_string(st)));
    }
    for (const auto& [name, _] : f.buttons)
      if (!state_.buttons.count(name)) fs("final_state.buttons." + name, "no button \"" + name + "\" in the scenario");
  }

  void check_goal() {
    if (!p_.solved) return;
    const io::Goal& g = s_.goal;
    for (const auto& [name, table] : g.objects) {
      auto it = state_.objects.find(name);
      if (it == state_.objects.end()) add(Check::goal, "goal.objects." + name, "no object \"" + name + "\"");
      else if (it->second.on != table)
        add(Check::goal, "goal.objects." + name, "\"" + name + "\" ends " + (it->second.on.empty() ? "in the hand" : "on " + it->second.on) + ", not on " + table);
    }
    if (g.robot_at_start) {
      const double dp = planar_distance(state_.robot, s_.robot.start), da = yaw_distance(state_.robot, s_.robot.start);
      if (dp > o_.start_position || da > o_.start_angle)
        add(Check::goal, "goal.robot_at_start", "robot ends " + fmt(dp) + " m / " + fmt(da) + " rad from its start", std::max(dp, da));
    }
    for (const auto& [name, on] : g.force_fields)
      if (const auto it = state_.force_fields.find(name); it != state_.force_fields.end() && it->second != on)
        add(Check::goal, "goal.force_fields." + name, std::string("\"") + name + "\" ends " + (it->second ? "enabled" : "disabled"));
    for (const auto& [name, st] : g.buttons)
      if (const auto it = state_.buttons.find(name); it != state_.buttons.end() && it->second != st)
        add(Check::goal, "goal.buttons." + name, "\"" + name + "\" ends " + std::string(io::to_string(it->second)));
  }

};

}  // namespace detail_validate

/// Re-checks `plan` against `scenario` for `robot`, in a world of backend `Backend` built from
/// `prototype` (see docs/validate.md for every rule and tolerance). An unsolved plan gives
/// `solved == false` and its reason, nothing else. Never calls a planner.
template <detail_validate::naming_backend Backend, humanoid_robot R>
ValidationReport validate_plan(const R& robot, const io::Scenario& scenario, const io::Plan& plan,
                               const ValidateOptions& options = {}, const Backend& prototype = Backend{}) {
  ValidationReport r;
  if (!plan.solved) {
    r.solved = false;
    r.reason = plan.reason.empty() ? "no reason given" : plan.reason;
    return r;
  }
  detail_validate::PlanChecker<R, Backend>(robot, scenario, plan, options, r, prototype).run();
  return r;
}

}  // namespace htamp::humanoid
