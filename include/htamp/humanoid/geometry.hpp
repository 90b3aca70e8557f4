#pragma once
// The geometry behind the humanoid domain, generic over the robot (humanoid_robot) and the
// collision backend: the samplers of the paper's section IV, one per kind of action value: object
// placements and grasps (Pick, Place), grasp and press configurations by the localized whole-body
// IK (Algorithm 2) from seeds with their standing trajectories (Pick, Place, PressDown,
// PressRelease), walking routes for the walking volume by RRT-connect or the star roadmap (Move,
// MoveHolding). The scenario's world is humanoid/world.hpp, the lazy collision tests
// humanoid/lazy_tests.hpp, the conversion to plan-file values humanoid/plan_export.hpp.
// Everything a sampler returns was checked here.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "htamp/collision/concepts.hpp"
#include "htamp/collision/placed_shape.hpp"
#include "htamp/constraints/tsr.hpp"
#include "htamp/constraints/tsr_factories.hpp"
#include "htamp/core/angles.hpp"
#include "htamp/core/workers.hpp"
#include "htamp/humanoid/concepts.hpp"
#include "htamp/humanoid/disc_reach.hpp"
#include "htamp/humanoid/execution_time.hpp"
#include "htamp/humanoid/lazy_tests.hpp"
#include "htamp/humanoid/options.hpp"
#include "htamp/humanoid/plan_export.hpp"
#include "htamp/humanoid/records.hpp"
#include "htamp/humanoid/world.hpp"
#include "htamp/io/plan.hpp"
#include "htamp/ik/hierarchy_fallback.hpp"
#include "htamp/ik/localized_ik.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/kinematics/floating_base.hpp"
#include "htamp/io/scenario.hpp"
#include "htamp/task/domain.hpp"
#include "htamp/walking/footsteps.hpp"
#include "htamp/walking/route_planner.hpp"
#include "htamp/walking/standing.hpp"
#include "htamp/walking/walking_volume.hpp"

namespace htamp::humanoid {

/// The largest distance from a link's frame origin to any point of its collision shapes (m): a
/// sphere of this radius about every frame origin covers the robot.
inline double link_reach(const collision::RobotGeometry& g) {
  double r = 0;
  for (const collision::LinkGeometry& l : g.links) {
    const collision::PlacedShape s = collision::place(l.shape, l.frame_T_shape);
    for (int c = 0; c < 8; ++c)  // the box's corners farthest from the frame origin bound the shape
      r = std::max(r, Vector3(c & 1 ? s.aabb.hi.x() : s.aabb.lo.x(), c & 2 ? s.aabb.hi.y() : s.aabb.lo.y(),
                              c & 4 ? s.aabb.hi.z() : s.aabb.lo.z()).norm());
  }
  return r;
}

/// The samplers of one scenario for robot `R` in backend `Backend`. Holds a reference to the
/// robot (which must outlive it) and everything else it needs; one per planner, one per thread.
template <humanoid_robot R, collision::collision_backend Backend>
class HumanoidGeometry {
 public:
  HumanoidGeometry(const R& robot, const io::Scenario& scenario, const GeometryParams& params,
                   const Backend& prototype = Backend{})
      : sc_(scenario),
        params_(params),
        robot_(&robot),
        seeds_(params_.seeds ? params_.seeds.get() : &robot.seeds),
        kin_(robot.model),
        ik_(robot.model),
        world_(sc_, robot.geometry, prototype),
        footsteps_(robot.footstep_params()),
        link_reach_(link_reach(robot.geometry)) {
    hand_side_ = sc_.robot.hand;
    palm_ = robot_->palm(hand_side_);
    // The links of the hand body and of its parent (the wrist), which touch the object they
    // grasp or release (the validator's set).
    const kin::JointId hand_body = robot_->model.frame(palm_).parent;
    for (Index f = 0; f < robot_->model.nframes(); ++f) {
      const kin::JointId b = robot_->model.frame(f).parent;
      if (b == hand_body || b == robot_->model.joint(hand_body).parent) contact_frames_.push_back(f);
    }
    volume_ = walking::derive_walking_volume(robot);
    // The plan file's walking box is centred on the base frame (plan-format.md): plan routes with
    // that same box, grown to cover the derived one on both sides.
    for (int i = 0; i < 2; ++i) {
      const double c = volume_.body.base_T_shape.translation()[i], h = 0.5 * volume_.body.box.size[i];
      volume_.body.box.size[i] = 2 * std::max(std::abs(c - h), std::abs(c + h));
      volume_.body.base_T_shape.translation()[i] = 0;
    }
    const walking::RoomBounds room{sc_.room.min.x(), sc_.room.max.x(), sc_.room.min.y(), sc_.room.max.y()};
    // Routes walked as the robot walks: facing along them where that takes fewer of its steps.
    walking::RouteParams rp;
    rp.forward_step = footsteps_.max_forward;
    rp.backward_step = footsteps_.max_backward;
    rp.lateral_step = footsteps_.max_lateral;
    rp.turn_step = footsteps_.max_turn;
    rp.footstep_model = footsteps_;
    rp.shortcut_attempts = params_.route_shortcuts;
    rp.shorten_attempts = std::max<std::size_t>(200, 4 * params_.route_shortcuts);
    rp.star_straight_first = params_.route_straight_first;
    free_routes_ = std::make_unique<walking::RoutePlanner<Backend>>(world_.statics, volume_, room, rp);
    field_routes_ = std::make_unique<walking::RoutePlanner<Backend>>(world_.with_fields, volume_, room, rp);
    holding_routes_ = std::make_unique<walking::RoutePlanner<Backend>>(world_.statics, volume_, room, rp);
    field_holding_routes_ = std::make_unique<walking::RoutePlanner<Backend>>(world_.with_fields, volume_, room, rp);
    standing_ = std::make_unique<walking::StandingPlanner<typename R::LegIk, Backend>>(
        robot_->model, walking::standing_legs(robot), world_.statics, params_.standing);
    build_records();
  }

  /// The threads the samplers plan standing trajectories on (PlannerOptions::threads).
  void set_threads(std::size_t threads) {
    team_ = threads > 1 ? std::make_unique<WorkerTeam>(threads) : nullptr;
    standing_->set_team(team_.get());
  }

  // --- names and counts -------------------------------------------------------------------
  std::size_t object_count() const { return sc_.objects.size(); }
  std::size_t button_count() const { return sc_.buttons.size(); }
  std::size_t field_count() const { return sc_.force_fields.size(); }
  std::size_t table_count() const { return sc_.tables.size(); }
  const std::string& object_name(std::size_t i) const { return sc_.objects[i].name; }
  const std::string& button_name(std::size_t k) const { return sc_.buttons[k].name; }
  const std::string& field_name(std::size_t m) const { return sc_.force_fields[m].name; }
  const std::string& table_name(std::size_t t) const { return sc_.tables[t].name; }
  io::Side hand() const { return sc_.robot.hand; }
  const R& robot() const { return *robot_; }

  // --- what the domain reads --------------------------------------------------------------
  Records& records() { return rec_; }
  const Records& records() const { return rec_; }
  std::size_t start_stance() const { return 0; }
  std::size_t initial_pose(std::size_t i) const { return initial_pose_[i]; }
  bool button_initially_active(std::size_t k) const { return sc_.buttons[k].state == io::ButtonState::Active; }
  bool field_initially_enabled(std::size_t m) const { return sc_.force_fields[m].enabled; }
  /// The fields that pressing button k down (or releasing it) switches, with their new state.
  const std::vector<std::pair<std::size_t, bool>>& fields_set_by(std::size_t k, bool down) const {
    return wiring_[2 * k + (down ? 0 : 1)];
  }
  const std::vector<std::pair<std::size_t, std::size_t>>& goal_tables() const { return goal_tables_; }
  bool goal_robot_at_start() const { return sc_.goal.robot_at_start; }
  const std::vector<std::pair<std::size_t, bool>>& goal_buttons() const { return goal_buttons_; }
  const std::vector<std::pair<std::size_t, bool>>& goal_fields() const { return goal_fields_; }
  const SamplerCounters& counters() const { return counters_; }

  // --- samplers ---------------------------------------------------------------------------
  /// A random resting pose of object i on table t (or any table when t = npos): footprint inside
  /// the top with a margin, within `table_reach` of an edge, and turned so that `grasp` (when
  /// given) approaches from that edge: the robot stands outside the table, so a hand reaching
  /// across the edge is the only way in.
  std::optional<std::size_t> sample_placement(std::size_t i, std::size_t t, std::size_t grasp, Rng& rng) {
    if (t == static_cast<std::size_t>(-1)) t = uniform_index(rng, sc_.tables.size());
    const io::TableSpec& table = sc_.tables[t];
    const io::ObjectSpec& o = sc_.objects[i];
    const double r = 0.5 * std::hypot(o.size.x(), o.size.y()) + params_.placement_margin;
    const double hx = 0.5 * table.size.x() - r, hy = 0.5 * table.size.y() - r;
    if (hx < 0 || hy < 0) return std::nullopt;
    // An edge (its inward normal in the table frame), then a point within reach of it.
    const std::vector<int>& edges = approachable_edges(t);
    const int edge = edges[uniform_index(rng, edges.size())];
    const double depth = uniform(rng, 0.0, std::min(params_.table_reach, edge < 2 ? 2 * hx : 2 * hy));
    double u = uniform(rng, -hx, hx), v = uniform(rng, -hy, hy);
    Vector2 inward;
    switch (edge) {
      case 0: u = -hx + depth; inward = Vector2(1, 0); break;
      case 1: u = hx - depth; inward = Vector2(-1, 0); break;
      case 2: v = -hy + depth; inward = Vector2(0, 1); break;
      default: v = hy - depth; inward = Vector2(0, -1); break;
    }
    double yaw = uniform(rng, -pi, pi);
    if (grasp != static_cast<std::size_t>(-1)) {
      // Turn the object so the robot, facing along the fingers (side grasps) or the hand's
      // top-grasp facing axis, faces `inward`.
      const Matrix3 object_R_palm = rec_.grasps[grasp].palm_T_object.inverse().linear();
      const Vector3 d = object_R_palm * facing_axis(grasp);
      yaw = std::atan2(inward.y(), inward.x()) - std::atan2(d.y(), d.x()) + uniform(rng, -0.2, 0.2);
    }
    const Pose2 planar = table.pose * Pose2{u, v, wrap_angle(yaw)};
    ObjectPose p;
    p.object = i;
    p.table = t;
    p.yaw = planar.yaw;
    p.world_T_object = planar.to_isometry(table.size.z() + 0.5 * o.size.z());
    rec_.poses.push_back(p);
    return rec_.poses.size() - 1;
  }

  /// The edges of table t (0: -x, 1: +x, 2: -y, 3: +y in the table frame) that the walking volume
  /// can stand facing, at some point along them, 0.45 m out (all four when none can).
  const std::vector<int>& approachable_edges(std::size_t t) {
    if (edges_.size() <= t) edges_.resize(sc_.tables.size());
    if (!edges_[t].empty()) return edges_[t];
    const io::TableSpec& table = sc_.tables[t];
    const double ax = 0.5 * table.size.x(), ay = 0.5 * table.size.y();
    const double out = 0.5 * volume_.body.box.size.x() + params_.edge_probe_clearance;
    for (int e = 0; e < 4; ++e) {
      bool ok = false;
      for (double s = -0.8; s <= 0.81 && !ok; s += 0.2) {
        Pose2 local;
        switch (e) {
          case 0: local = {-ax - out, s * ay, 0}; break;
          case 1: local = {ax + out, s * ay, pi}; break;
          case 2: local = {s * ax, -ay - out, 0.5 * pi}; break;
          default: local = {s * ax, ay + out, -0.5 * pi}; break;
        }
        ok = free_routes_->is_valid(table.pose * local);
      }
      if (ok) edges_[t].push_back(e);
    }
    if (edges_[t].empty()) edges_[t] = {0, 1, 2, 3};
    return edges_[t];
  }

  /// A grasp of the object at pose p: most often (grasp_reuse) one that a manipulation of the
  /// object already made and that fits the pose, so that samples meet in the same states (a pick
  /// made with it serves every place regressed with it, where grasps always drawn anew would
  /// never coincide); else one drawn from the hand's grasp regions (Task Space Regions of the
  /// box) that a robot standing outside the table can make: the robot faces along the fingers
  /// (side grasps) or the hand's top-grasp facing axis, so the region's yaw is drawn to face in
  /// across an approachable edge within reach (within grasp_aim); side grasps come from the
  /// regions whose roll the hand's seeds have. A drawn grasp stays open (the IK may end the hand
  /// anywhere in its region) until a manipulation makes it; the object's one open grasp record is
  /// reused, so failed samples leave none behind.
  std::size_t choose_grasp(std::size_t object, std::size_t pose, Rng& rng) {
    std::vector<std::size_t> made;
    for (const std::size_t k : grasps_of_[object])
      if (!rec_.grasps[k].open && grasp_fits(k, pose)) made.push_back(k);
    if (!made.empty() && uniform(rng, 0.0, 1.0) < params_.grasp_reuse) return made[uniform_index(rng, made.size())];
    const ObjectPose& p = rec_.poses[pose];
    const io::TableSpec& table = sc_.tables[p.table];
    const std::array<double, 4> reach = edge_distances(p);
    const double normal[4] = {0, pi, 0.5 * pi, -0.5 * pi};  // each edge's inward normal, table frame
    std::array<double, 4> aims{};
    std::size_t n_aims = 0;
    for (const int e : approachable_edges(p.table))
      if (reach[static_cast<std::size_t>(e)] <= params_.table_reach + params_.grasp_edge_slack) aims[n_aims++] = normal[e];
    const std::vector<GraspRegion>& regions = regions_of_[object];
    const HandLayout layout = robot_->hand_layout(hand_side_);
    std::vector<std::size_t> usable;
    for (std::size_t r = 0; r < regions.size(); ++r) {
      const Matrix3 world_R_hand = p.world_T_object.linear() * constraints::pose_at(regions[r].region, Vector6::Zero()).linear();
      if (regions[r].kind != "side" || (world_R_hand * layout.side_up).z() >= 0.5) usable.push_back(r);
    }
    if (usable.empty())
      for (std::size_t r = 0; r < regions.size(); ++r) usable.push_back(r);
    std::size_t g = grasps_of_[object].empty() ? static_cast<std::size_t>(-1) : grasps_of_[object].back();
    if (g == static_cast<std::size_t>(-1) || !rec_.grasps[g].open) {
      rec_.grasps.push_back({});
      g = rec_.grasps.size() - 1;
      grasps_of_[object].push_back(g);
    }
    for (int attempt = 0; attempt < 8; ++attempt) {
      const std::size_t r = usable[uniform_index(rng, usable.size())];
      const constraints::TaskSpaceRegion& region = regions[r].region;
      Vector6 d = constraints::sample_coordinates(region, rng, region.Bw);
      if (n_aims > 0 && constraints::is_full_circle(region.Bw(constraints::axis::yaw, 0), region.Bw(constraints::axis::yaw, 1))) {
        // Yaw turns the hand about the box's vertical axis: aim the facing axis at d's yaw 0, turn.
        d[constraints::axis::yaw] = 0;
        const Matrix3 world_R_hand = p.world_T_object.linear() * constraints::pose_at(region, d).linear();
        const Vector3 f = world_R_hand * (regions[r].kind == "side" ? layout.fingers : layout.top_facing);
        const double aim = table.pose.yaw + aims[uniform_index(rng, n_aims)];
        d[constraints::axis::yaw] = wrap_angle(aim - std::atan2(f.y(), f.x()) + uniform(rng, -params_.grasp_aim, params_.grasp_aim));
      }
      rec_.grasps[g] = {object, constraints::pose_at(region, d).inverse(), regions[r].kind, r, true};
      if (grasp_fits(g, pose)) break;
    }
    return g;
  }

  /// The hand-frame axis the robot faces along when it makes grasp g.
  Vector3 facing_axis(std::size_t g) const {
    const humanoid::HandLayout a = robot_->hand_layout(hand_side_);
    return rec_.grasps[g].kind == "side" ? a.fingers : a.top_facing;
  }

  /// Whether grasp g of the object resting at pose p can be made by a robot standing outside the
  /// table (choose_grasp's criterion): side grasps keep the roll of the hand's seeds, and the way
  /// the robot faces (along the fingers for side grasps, the palm's x axis for top grasps) points
  /// in across a table edge within reach.
  bool grasp_fits(std::size_t g, std::size_t pose) const {
    const ObjectPose& p = rec_.poses[pose];
    const io::TableSpec& table = sc_.tables[p.table];
    const Matrix3 world_R_palm = p.world_T_object.linear() * rec_.grasps[g].palm_T_object.inverse().linear();
    const bool side = rec_.grasps[g].kind == "side";
    if (side && (world_R_palm * robot_->hand_layout(hand_side_).side_up).z() < 0.5) return false;
    const Vector3 heading = world_R_palm * facing_axis(g);
    const Pose2 h = Pose2{0, 0, table.pose.yaw}.inverse() * Pose2{heading.x(), heading.y(), 0};
    const std::array<double, 4> reach = edge_distances(p);
    const double inward[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (std::size_t e = 0; e < 4; ++e)
      if (reach[e] <= params_.table_reach + params_.grasp_edge_slack && h.x * inward[e][0] + h.y * inward[e][1] > 0.97)
        return true;
    return false;
  }

  /// How far object pose p lies from each edge of its table (0: -x, 1: +x, 2: -y, 3: +y in the
  /// table frame, as approachable_edges numbers them).
  std::array<double, 4> edge_distances(const ObjectPose& p) const {
    const io::TableSpec& table = sc_.tables[p.table];
    const Pose2 local = table.pose.inverse() * planar_of(p.world_T_object);
    return {local.x + 0.5 * table.size.x(), 0.5 * table.size.x() - local.x, local.y + 0.5 * table.size.y(),
            0.5 * table.size.y() - local.y};
  }

  /// A grasp to place object i with, when the state does not say which: one that a sampled pick
  /// of i already used (the object must be picked with the grasp it is placed with), else one
  /// that fits i where it starts.
  std::size_t choose_place_grasp(std::size_t object, Rng& rng) {
    std::vector<std::size_t> picked;
    for (const Manipulation& m : rec_.manipulations)
      if (m.type == Manipulation::Type::Pick && m.subject == object) picked.push_back(m.grasp);
    if (!picked.empty() && uniform(rng, 0.0, 1.0) < 0.8) return picked[uniform_index(rng, picked.size())];
    return choose_grasp(object, initial_pose_[object], rng);
  }

  /// sample_manipulation with objects at rest standing in the fixed world as obstacles, each
  /// (object, pose): the target configuration and the standing trajectory keep clear of them.
  /// For a motion drawn again where those objects are known to stay (action elimination,
  /// humanoid/shorten.hpp); the search's samples leave objects to the lazy tests instead.
  std::optional<std::size_t> sample_manipulation_among(Manipulation::Type type, std::size_t subject, std::size_t grasp,
                                                       std::size_t pose, task::SampleContext& ctx,
                                                       const std::vector<std::pair<std::size_t, std::size_t>>& objects) {
    struct Obstacles {  // removed again however the sampler returns
      Backend& world;
      std::vector<collision::ObjectId> ids;
      ~Obstacles() {
        for (const collision::ObjectId id : ids) world.remove_object(id);
      }
    } added{world_.statics, {}};
    for (const auto& [object, at] : objects)
      added.ids.push_back(world_.statics.add_object("", collision::Box{sc_.objects[object].size}, rec_.poses[at].world_T_object));
    // After the search: nothing refines, so the motion is planned in full.
    lazy_allowed_ = false;
    auto made = sample_manipulation(type, subject, grasp, pose, ctx);
    lazy_allowed_ = true;
    return made;
  }

  /// A Pick, Place or Press: the whole-body target configuration (Algorithm 2, then the feet
  /// squared up on a walkable stance), the approach check of the walking volume there, and the
  /// standing trajectory from walk-ready, all checked against the fixed world. Objects and force
  /// fields are left to the conditions (the lazy tests) and recorded.
  std::optional<std::size_t> sample_manipulation(Manipulation::Type type, std::size_t subject, std::size_t grasp,
                                                 std::size_t pose, task::SampleContext& ctx) {
    const Clock::time_point t0 = Clock::now();
    Manipulation m;
    m.type = type;
    m.subject = subject;
    m.grasp = grasp;
    m.pose = pose;
    const bool pick = type == Manipulation::Type::Pick, place = type == Manipulation::Type::Place;
    if (pick) {
      // A place at this pose with this grasp was checked holding the object all the way: its
      // motion, reversed in time, is a pick (approach empty-handed, depart holding).
      for (std::size_t k = 0; k < rec_.manipulations.size(); ++k) {
        const Manipulation& other = rec_.manipulations[k];
        if (other.type != Manipulation::Type::Place || other.pose != pose || other.grasp != grasp || other.twinned ||
            other.pending || other.infeasible)
          continue;
        rec_.manipulations[k].twinned = true;
        Manipulation twin = other;
        twin.type = Manipulation::Type::Pick;
        twin.holding_in = false;
        twin.holding_out = true;
        twin.seconds = 0;  // no sampling: the place's motion, paid for once
        ++counters_.pick;
        rec_.manipulations.push_back(std::move(twin));
        return rec_.manipulations.size() - 1;
      }
    }
    if (pick || place) {
      if (!grasp_fits(grasp, pose)) {  // no stance outside the table reaches it: skip the IK
        ++(pick ? counters_.pick : counters_.place);
        return fail(counters_.approach_failures);
      }
      m.world_T_palm = rec_.poses[pose].world_T_object * rec_.grasps[grasp].palm_T_object.inverse();
      m.holding_in = place;
      m.holding_out = pick;
      ++(pick ? counters_.pick : counters_.place);
    } else {
      m.world_T_palm = robot_->press_pose(sc_.buttons[subject].position, uniform(ctx.rng, -pi, pi));
      ++counters_.press;
    }
    // Algorithm 2 (ik/localized_ik.hpp) from the seeds nearest the target, each squared up into a
    // walk-ready stance (the footsteps end that way) and checked for the approach: the walking
    // volume must be able to stand there. The first seed that passes all three is taken.
    ik::StanceConstraints free = robot_->free_feet();
    free.hand = ik::HandConstraint{palm_, m.world_T_palm};
    // An open grasp: the hand may end anywhere in its region (the TSR distance in the IK), and the
    // grasp is where it ends.
    const bool open_grasp = (pick || place) && rec_.grasps[grasp].open;
    if (open_grasp)
      free.hand->region = constraints::placed_at(rec_.poses[pose].world_T_object,
                                                 regions_of_[subject][rec_.grasps[grasp].region].region);
    const auto self_collision = [this](const Eigen::Ref<const VectorX>& q) { return self_collides(q); };
    std::optional<VectorX> q;
    Pose2 base;
    const auto ranked = seeds_->ranked(robot_->model, kin_, robot_->palm_name(hand_side_), m.world_T_palm);
    int tried = 0;
    for (const ik::Seed* seed : ranked) {
      if (tried++ >= params_.grasp_seeds || ctx.budget.should_stop()) break;
      ++counters_.ik_calls;
      auto q_free = ik::find_grasping_configuration(robot_->model, robot_->limbs, free, robot_->pelvis, seed->q,
                                                    ctx.rng, ik_, {}, self_collision);
      if (!q_free) {
        ++counters_.ik_failures;
        continue;
      }
      base = robot_->stance_of(kin_, *q_free);
      if (params_.trace) std::fprintf(stderr, "seed %s base %.3f %.3f %.3f valid %d\n", seed->name.c_str(), base.x, base.y, base.yaw, (int)free_routes_->is_valid(base));
      if (!free_routes_->is_valid(base)) {
        ++counters_.approach_failures;
        continue;
      }
      ik::StanceConstraints fixed = robot_->fixed_feet(base);
      fixed.hand = free.hand;
      q = ik::solve_grasp_ik_with_fallback(robot_->model, robot_->limbs, fixed, *q_free, ik_, ik_fallback_, {}, self_collision);
      if (params_.trace) std::fprintf(stderr, "  fixed: %s\n", q ? ik::check_stance_constraints(robot_->model, kin_, fixed, *q, self_collision).describe().c_str() : ("nores " + ik_.stats.report.describe()).c_str());
      if (q && ik::check_stance_constraints(robot_->model, kin_, fixed, *q, self_collision).ok()) break;
      q.reset();
      ++counters_.ik_failures;
    }
    if (!q) return std::nullopt;
    if (open_grasp) {  // made: the grasp is where the hand ended (until a check below fails)
      kin::forward_kinematics(robot_->model, kin_, *q);
      m.world_T_palm = kin::frame_placement(robot_->model, kin_, palm_);
      rec_.grasps[grasp].palm_T_object = m.world_T_palm.inverse() * rec_.poses[pose].world_T_object;
      rec_.grasps[grasp].open = false;
    }
    const auto failed = [&](std::uint64_t& counter) {
      if (open_grasp) rec_.grasps[grasp].open = true;
      return fail(counter);
    };
    const bool holding_any = m.holding_in || m.holding_out;
    if (holding_any) attach_held(grasp);
    if (arm_in_world_collision(*q, holding_any)) {
      if (params_.trace) std::fprintf(stderr, "  target config collides\n");
      detach_held();
      return failed(counters_.standing_failures);
    }
    // The standing trajectory walk-ready -> target, feet fixed, balanced, collision-checked (a
    // Pick's or Place's drawn after the search through the lift, standing_via_lift); with lazy
    // standing a blocked straight path leaves the constrained RRT-connect to refinement.
    const VectorX q_walk = robot_->walk_ready_at(base);
    const bool lazy = params_.lazy_standing && lazy_allowed_;
    const walking::StandingResult trajectory = (pick || place) && !lazy_allowed_
                                                   ? standing_via_lift(q_walk, *q, base, m.world_T_palm, ctx)
                                                   : standing_->plan(q_walk, *q, ctx.budget, ctx.rng, !lazy);
    detach_held();
    if (lazy && trajectory.straight_blocked) {
      m.stance = add_stance(base);
      m.pending = true;
      m.q_target = *q;
      record_motion(m, straight_interpolation(q_walk, *q), grasp, holding_any);
      m.reach_radius += params_.pending_reach_margin;
      ++counters_.standing_deferred;
      m.seconds = seconds_since(t0);
      rec_.manipulations.push_back(std::move(m));
      return rec_.manipulations.size() - 1;
    }
    if (params_.trace) std::fprintf(stderr, "  standing: %s\n", trajectory.ok() ? "ok" : trajectory.failure.c_str());
    if (!trajectory.ok()) return failed(counters_.standing_failures);
    if ((pick || place) && !clears_manipulated_object(trajectory.path, m)) return failed(counters_.standing_failures);
    m.stance = add_stance(base);
    record_motion(m, std::move(trajectory.path), grasp, holding_any);
    m.seconds = seconds_since(t0);
    rec_.manipulations.push_back(std::move(m));
    return rec_.manipulations.size() - 1;
  }

  /// A Pick's or Place's standing trajectory walk-ready -> q (the hand at world_T_palm, the feet
  /// at `base`), for a motion drawn after the search: the straight path where it is free; else
  /// through the lift, q with the hand GeometryParams::approach_lift higher and its orientation
  /// kept (IK from q): walk-ready -> lift (straight, else the constrained RRT-connect), then the
  /// straight descent lift -> q; else the constrained RRT-connect walk-ready -> q. The straight
  /// path from walk-ready swings the forearm through the table's edge, and a hand among blocks a
  /// few centimetres apart reaches its grasp only from above: a passage the RRT-connect from
  /// walk-ready rarely finds, and the descent is what an arm does there (docs/humanoid.md,
  /// Standing trajectories through the lift).
  walking::StandingResult standing_via_lift(const VectorX& q_walk, const VectorX& q, const Pose2& base,
                                            const Isometry3& world_T_palm, task::SampleContext& ctx) {
    walking::StandingResult straight = standing_->plan(q_walk, q, ctx.budget, ctx.rng, false);
    if (straight.ok() || !straight.straight_blocked) return straight;  // free, or an end refused
    if (const std::optional<VectorX> q_lift = lift_of(q, base, world_T_palm)) {
      const walking::StandingResult descent = standing_->plan(*q_lift, q, ctx.budget, ctx.rng, false);
      walking::StandingResult up;  // not solved unless planned below
      if (descent.ok()) up = standing_->plan(q_walk, *q_lift, ctx.budget, ctx.rng);
      if (up.ok()) {
        up.path.insert(up.path.end(), descent.path.begin() + 1, descent.path.end());
        up.projections += descent.projections;
        return up;
      }
    }
    return standing_->plan(q_walk, q, ctx.budget, ctx.rng);
  }

  /// The lift of standing_via_lift: q with the hand GeometryParams::approach_lift above
  /// world_T_palm, its orientation kept and the feet at `base` (fixed-feet IK from q, checked as
  /// a target is); nullopt when the IK misses or the lift is off.
  std::optional<VectorX> lift_of(const VectorX& q, const Pose2& base, const Isometry3& world_T_palm) {
    if (!(params_.approach_lift > 0)) return std::nullopt;
    ik::StanceConstraints fixed = robot_->fixed_feet(base);
    Isometry3 lifted = world_T_palm;
    lifted.translation().z() += params_.approach_lift;
    fixed.hand = ik::HandConstraint{palm_, lifted};
    const auto self_collision = [this](const Eigen::Ref<const VectorX>& c) { return self_collides(c); };
    std::optional<VectorX> q_lift =
        ik::solve_grasp_ik_with_fallback(robot_->model, robot_->limbs, fixed, q, ik_, ik_fallback_, {}, self_collision);
    if (q_lift && !ik::check_stance_constraints(robot_->model, kin_, fixed, *q_lift, self_collision).ok()) q_lift.reset();
    return q_lift;
  }

  /// Lazy standing's refinement (HumanoidDomain::refine): plans the standing trajectory of pending
  /// manipulation k now (the constrained RRT-connect, as sample_manipulation would have) and
  /// checks it as sample_manipulation does. It replaces the stand-in only if it may touch no
  /// object the stand-in may not and passes no force field the stand-in does not: the action's
  /// conditions were made from those. Up to `refine_attempts` trajectories are planned;
  /// Infeasible (the record marked so) when none passes, Unchanged for a motion not pending.
  task::Refinement refine_manipulation(std::size_t k, task::SampleContext& ctx) {
    Manipulation& m = rec_.manipulations[k];
    if (!m.pending) return m.infeasible ? task::Refinement::Infeasible : task::Refinement::Unchanged;
    const Clock::time_point t0 = Clock::now();
    m.pending = false;
    ++counters_.standing_refined;
    const bool holding_any = m.holding_in || m.holding_out;
    const VectorX q_walk = robot_->walk_ready_at(rec_.stances[m.stance].base);
    Manipulation real = m;
    bool ok = false;
    // A motion the checks below refuse (it passes a field or nears an object the stand-in does
    // not) is planned again, with the RRT-connect's next random draws.
    for (int attempt = 0; attempt < params_.refine_attempts && !ok && !ctx.budget.should_stop(); ++attempt) {
      if (holding_any) attach_held(m.grasp);
      walking::StandingResult trajectory = standing_->plan(q_walk, m.q_target, ctx.budget, ctx.rng);
      detach_held();
      real.trajectory.clear();
      real.fields_hit.clear();
      ok = trajectory.ok();
      if (!ok) continue;
      const bool pick_or_place = m.type == Manipulation::Type::Pick || m.type == Manipulation::Type::Place;
      ok = !pick_or_place || clears_manipulated_object(trajectory.path, real);
      if (ok) record_motion(real, std::move(trajectory.path), m.grasp, holding_any);
      // The action requires clearance of the objects the stand-in may touch (HumanoidDomain::
      // require_clear): the real motion may touch no other.
      for (std::size_t i = 0; ok && i < object_count(); ++i)
        ok = !humanoid::may_touch(sc_, real, i) || humanoid::may_touch(sc_, m, i);
      ok = ok && std::includes(m.fields_hit.begin(), m.fields_hit.end(), real.fields_hit.begin(), real.fields_hit.end());
    }
    m.seconds += seconds_since(t0);
    if (!ok) {
      m.infeasible = true;
      ++counters_.refine_failures;
      return task::Refinement::Infeasible;
    }
    m.trajectory = std::move(real.trajectory);
    m.fields_hit = std::move(real.fields_hit);
    m.reach_center = real.reach_center;
    m.reach_radius = real.reach_radius;
    m.q_target.resize(0);
    return task::Refinement::Refined;
  }

  /// A walking route between two stances (holding an object with `grasp` when `holding`).
  std::optional<std::size_t> sample_route(std::size_t from, std::size_t to, bool holding, std::size_t grasp,
                                          task::SampleContext& ctx) {
    const Clock::time_point t0 = Clock::now();
    ++counters_.move;
    Route route;
    route.from = from;
    route.to = to;
    route.holding = holding;
    route.grasp = grasp;
    if (params_.strategy == RouteStrategy::Deferred) {
      route.deferred = true;  // assumed feasible; planned for the final plan only
      rec_.routes.push_back(std::move(route));
      return rec_.routes.size() - 1;
    }
    ++counters_.route_calls;
    const Pose2 a = rec_.stances[from].base, b = rec_.stances[to].base;
    const StopCondition stop = ctx.budget.with_iterations(params_.route_iterations);
    std::vector<Pose2> path;
    if (!walk(a, b, holding, grasp, stop, ctx.rng, path)) return fail(counters_.route_failures);
    route.fields_crossed = fields_crossed(path, holding, grasp);
    const std::array<std::size_t, 3> pair{from, to, holding ? grasp : static_cast<std::size_t>(-1)};
    if (!route.fields_crossed.empty() && !no_way_around_.count(pair)) {
      // Prefer a way around the fields, when there is one, over a condition on them. A short try,
      // once per stance pair: where a field closes a doorway no way around exists, and each
      // attempt would spend its whole budget (in the puzzle, every route between two rooms).
      std::vector<Pose2> around;
      if (walk_avoiding_fields(a, b, holding, grasp, ctx.budget.with_iterations(params_.route_iterations / 10), ctx.rng, around)) {
        path = std::move(around);
        route.fields_crossed.clear();
      } else {
        no_way_around_.insert(pair);
      }
    }
    route.waypoints = std::move(path);
    route.seconds = seconds_since(t0);
    rec_.routes.push_back(std::move(route));
    return rec_.routes.size() - 1;
  }

  /// For the deferred strategy: a route planned now, with the fields as they are (`fields_on`).
  std::optional<std::vector<Pose2>> plan_route_now(std::size_t from, std::size_t to, bool holding, std::size_t grasp,
                                                   const std::vector<bool>& fields_on, Rng& rng, const StopCondition& stop) {
    if (!disc_reach(fields_on).may_connect(rec_.stances[from].base, rec_.stances[to].base)) return std::nullopt;
    std::vector<Pose2> path;
    const bool ok = in_world_of_state(fields_on, holding, grasp, [&](walking::RoutePlanner<Backend>&) {
      return walk_avoiding_fields(rec_.stances[from].base, rec_.stances[to].base, holding, grasp,
                                  stop.with_iterations(4 * params_.route_iterations), rng, path);
    });
    if (!ok) return std::nullopt;
    return path;
  }

  /// Two routes walked one after the other (`second` starts where `first` ends) as one route:
  /// joined, then shortened as one path in the world as it is (`fields_on`, the held object's
  /// volume when holding). The joined route as it is when it does not pass the route planner's
  /// check in that world (a piece may have been checked without the fields it keeps clear of).
  std::vector<Pose2> join_routes(const std::vector<Pose2>& first, const std::vector<Pose2>& second, bool holding,
                                 std::size_t grasp, const std::vector<bool>& fields_on, Rng& rng) {
    std::vector<Pose2> joined = first;
    joined.insert(joined.end(), second.begin() + (second.empty() ? 0 : 1), second.end());
    in_world_of_state(fields_on, holding, grasp, [&](walking::RoutePlanner<Backend>& planner) { return planner.shorten(joined, rng); });
    return joined;
  }

  /// A route of the final plan, shortened (RoutePlanner::shorten: straight where it can be) and
  /// planned again from end to end in the world as it is then (`fields_on`, the held object's
  /// volume when holding) by RRT-connect and its shortcuts, up to `tries` times (with
  /// `until_near_straight`, not once the walk is within a fifth of turning, walking straight and
  /// turning), each walked facing where it goes
  /// (RoutePlanner::walk_forward); the one with the fewest footstep increments (of those, the
  /// shortest) is returned, its
  /// corners pulled in (RoutePlanner::pull_tight) and walked round (RoutePlanner::round_corners),
  /// and no longer than GeometryParams::max_detour times the disc's shortest path (keep_short). A
  /// search route came through the star roadmap's centre, or was planned with other fields on, so
  /// it may go round an obstacle the long way.
  std::vector<Pose2> reroute(std::vector<Pose2> route, bool holding, std::size_t grasp, const std::vector<bool>& fields_on,
                             Rng& rng, int tries = 2, bool until_near_straight = true) {
    if (route.size() < 2) return route;
    in_world_of_state(fields_on, holding, grasp, [&](walking::RoutePlanner<Backend>& planner) {
      planner.remember_motions(true);  // this world and volume only: forgotten on the way out
      struct Forget {
        walking::RoutePlanner<Backend>& p;
        ~Forget() { p.remember_motions(false); }
      } forget{planner};
      planner.shorten(route, rng);
      std::vector<std::vector<Pose2>> shortened{route};  // end-to-end walks before walk_forward, for keep_short
      planner.walk_forward(route);
      double best = planner.route_steps(route);
      // Turn to face the far end, walk straight to it, turn to its heading (unchecked: a yardstick).
      const Pose2 a = route.front(), b = route.back();
      const double along = std::atan2(b.y - a.y, b.x - a.x);
      const double straight = planner.route_steps({a, Pose2{a.x, a.y, along}, Pose2{b.x, b.y, along}, b});
      // A fresh RRT-connect walk s -> e (planned with the search's shortcuts: shortened in full),
      // with the straight steps a -> s and e -> b where those differ, walked facing where it goes
      // and kept when it takes fewer increments.
      std::vector<Pose2> alt;
      const auto try_walk = [&](const Pose2& s, const Pose2& e) {
        if (!planner.plan(s, e, StopCondition::after_iterations(params_.route_iterations), rng, alt).solved()) return;
        planner.shorten(alt, rng);
        if (!(s == a)) alt.insert(alt.begin(), a);
        if (!(e == b)) alt.push_back(b);
        if (s == a && e == b) shortened.push_back(alt);
        planner.walk_forward(alt);
        // Fewest increments, and of those the shortest walk.
        const double c = planner.route_steps(alt);
        if ((c < best || (c == best && walking::planar_length(alt) < walking::planar_length(route) - 1e-9)) && planner.check_route(alt))
          best = c, route = alt;
      };
      for (int k = 0; k < tries && (!until_near_straight || best > 1.2 * straight); ++k) try_walk(a, b);
      // An end in a gap that the volume fits only facing one way: stepped straight out of it to
      // where it can turn (RoutePlanner::turning_room), and the walk planned between those poses.
      const Pose2 s = planner.turning_room(a, params_.turning_room_reach).value_or(a);
      const Pose2 e = planner.turning_room(b, params_.turning_room_reach).value_or(b);
      if (!(s == a) || !(e == b)) try_walk(s, e);
      best -= planner.pull_tight(route);     // the chosen walk's corners pulled in
      best -= planner.round_corners(route);  // and walked round, turning as it goes
      if (keep_short(planner, route, shortened, fields_on, rng)) best = planner.route_steps(route);
      if (remember_walks_) {  // the fewest-step walk between these ends in this world so far
        auto [it, fresh] = best_walks_.try_emplace(WalkKey{a.x, a.y, a.yaw, b.x, b.y, b.yaw, holding, holding ? grasp : 0, fields_on}, route);
        if (!fresh && planner.route_steps(it->second) < best) route = it->second;
        else it->second = route;
      }
      return true;
    });
    return route;
  }
  /// A final plan's walk longer than GeometryParams::max_detour times the shortest path of the
  /// disc inscribed in the walking volume between its ends (DiscDistance, a length no walk beats):
  /// replaced by the walk of fewest footsteps (plan_footsteps, footprints not checked) within that
  /// length, if one is found. The fewest-step walk goes the long way where it steps back from a
  /// table to turn on the spot, or round a table's corner facing along rather than sidestepping
  /// past it. Candidates: each end-to-end walk that reroute shortened (`shortened`: RRT-connect's
  /// and the search's) and two fresh RRT-connect walks, up to twelve while none gives one short
  /// enough (a walk past a doorway or a pedestal is short enough only where it sidesteps on the
  /// right line); each walked forward with a weight of 4, then 20, then 100 steps per metre on its
  /// length (RoutePlanner::walk_forward), its corners pulled in and walked round, until it is
  /// short enough. Else, as a last resort, a shortened walk as planned (sidestepping), when short
  /// enough. A route within the length, or unmeasured (an end the disc does not fit, no disc
  /// path), is left as it is. The disc is the walking box's, not the held object's: inside every
  /// volume the walk may have, so still a length no walk beats. Returns whether `route` was
  /// replaced.
  bool keep_short(walking::RoutePlanner<Backend>& planner, std::vector<Pose2>& route,
                  std::vector<std::vector<Pose2>>& shortened, const std::vector<bool>& fields_on, Rng& rng) {
    if (!(params_.max_detour > 0) || route.size() < 2) return false;
    const Pose2 a = route.front(), b = route.back();
    const double length = walking::planar_length(route);
    const double straight = std::hypot(b.x - a.x, b.y - a.y);
    if (length <= params_.max_detour * straight) return false;  // no disc path is shorter than the line
    const double limit = params_.max_detour * disc_distance(fields_on).shortest(Vector2(a.x, a.y), Vector2(b.x, b.y));
    if (!std::isfinite(limit) || length <= limit) return false;
    // Footsteps as the footstep planner takes them (footprints not checked): a walk that turns
    // while it sidesteps takes more than its centre increments say.
    const auto all_clear = [](walking::Foot, const Pose2&) { return true; };
    const auto cost = [&](const std::vector<Pose2>& w) {
      const walking::FootstepResult f = walking::plan_footsteps(w, footsteps_, all_clear);
      return f.ok() ? static_cast<double>(f.steps.size()) : 2 * planner.route_steps(w);
    };
    double fewest = std::numeric_limits<double>::infinity();
    std::vector<Pose2> walked;
    const auto walk = [&](const std::vector<Pose2>& path) {
      for (const double per_metre : {4.0, 20.0, 100.0}) {
        walked = path;
        planner.walk_forward(walked, per_metre);
        if (walking::planar_length(walked) > 1.3 * limit) continue;  // no pulling in brings it back
        planner.pull_tight(walked);
        planner.round_corners(walked);
        if (walking::planar_length(walked) > limit) continue;
        if (const double c = cost(walked); c < fewest && planner.check_route(walked)) fewest = c, route = walked;
        return;  // a heavier weight only walks it shorter, in more steps
      }
    };
    for (const std::vector<Pose2>& path : shortened) walk(path);
    for (int k = 0; k < 12 && (k < 2 || !std::isfinite(fewest)); ++k) {
      std::vector<Pose2> path;
      if (!planner.plan(a, b, StopCondition::after_iterations(params_.route_iterations), rng, path).solved()) continue;
      planner.shorten(path, rng);
      walk(path);
      shortened.push_back(std::move(path));
    }
    if (std::isfinite(fewest)) return true;
    for (const std::vector<Pose2>& path : shortened)
      if (walking::planar_length(path) <= limit && cost(path) < fewest && planner.check_route(path)) fewest = cost(path), route = path;
    return std::isfinite(fewest);
  }

  /// reroute() keeps the walk of fewest steps it found between two poses in one world (fields,
  /// held object) and answers with it when a new one is no better (the anytime phase that plans
  /// the walks of one task plan again and again, PlannerOptions::optimize).
  void remember_walks(bool on) { remember_walks_ = on; }

  // --- lazy tests (humanoid/lazy_tests.hpp) -----------------------------------------------
  bool may_touch(const Manipulation& m, std::size_t object) const { return humanoid::may_touch(sc_, m, object); }
  bool object_clear_of(const Manipulation& m, const ObjectPose& p) {
    std::optional<collision::HeldObject> held;
    if (m.holding_in || m.holding_out) held = held_object(m.grasp);
    return humanoid::object_clear_of(sc_, world_, rec_, m, p, held, robot_->model, kin_);
  }

  /// Why a search that ran out of time found nothing, as far as the samples tell: the goal parts
  /// that no sample ever reached (a goal object never grasped, a goal table no hand placement or
  /// no walking route reached, a goal button never pressed). Empty when every part was reached.
  std::string diagnose() const {
    std::string out;
    const auto add = [&out](const std::string& s) { out += (out.empty() ? "" : "; ") + s; };
    using T = Manipulation::Type;
    for (const auto& [object, table] : goal_tables_) {
      if (rec_.poses[initial_pose_[object]].table == table) continue;
      bool grasped = false, placed = false, walked = false;
      for (const Manipulation& m : rec_.manipulations) {
        if (m.subject != object || (m.type != T::Pick && m.type != T::Place)) continue;
        grasped = grasped || m.type == T::Pick;
        if (m.type != T::Place || rec_.poses[m.pose].table != table) continue;
        placed = true;
        for (const Route& r : rec_.routes) walked = walked || r.to == m.stance;
      }
      const std::string& o = object_name(object), &t = table_name(table);
      if (!grasped) add("no grasp of " + o + " was found (the hand reaches it from no stance)");
      else if (!placed) add("no placement of " + o + " on table " + t + " was reached by the hand");
      else if (!walked) add("no walking route reached a stance at table " + t);
    }
    for (const auto& [k, active] : goal_buttons_) {
      if (button_initially_active(k) == active) continue;
      bool pressed = false;
      for (const Manipulation& m : rec_.manipulations)
        pressed = pressed || ((m.type == T::PressDown || m.type == T::PressRelease) && m.subject == k);
      if (!pressed) add("no press of button " + button_name(k) + " was found");
    }
    return out;
  }

  // --- what the planner reads -------------------------------------------------------------
  const walking::WalkingVolume& walking_volume() const { return volume_; }
  const walking::FootstepParams& footstep_params() const { return footsteps_; }

  /// What a walk takes to carry out (s), the anytime bound's cost (task::ActionBody::bound_cost):
  /// between consecutive waypoints, turning on the spot and walking forward at the footstep
  /// limits, at the step duration (1 s per step where the robot gives none).
  double route_seconds(const Route& route) const {
    const double step = footsteps_.step_duration > 0 ? footsteps_.step_duration : 1.0;
    double steps = 0;
    for (std::size_t i = 1; i < route.waypoints.size(); ++i) {
      const Pose2& a = route.waypoints[i - 1];
      const Pose2& b = route.waypoints[i];
      steps += std::hypot(b.x - a.x, b.y - a.y) / footsteps_.max_forward +
               std::abs(wrap_angle(b.yaw - a.yaw)) / footsteps_.max_turn;
    }
    return steps * step;
  }
  /// What a manipulation takes (s): its standing trajectory there and back at the joint velocity
  /// limits (humanoid/execution_time.hpp).
  double manipulation_seconds(const Manipulation& m) const {
    double s = 0;
    for (std::size_t i = 1; i < m.trajectory.size(); ++i)
      s += motion_seconds(robot_->model, m.trajectory[i - 1], m.trajectory[i]);
    return 2 * s;
  }
  bool footprint_clear(walking::Foot foot, const Pose2& sole, const std::vector<bool>& fields_on) const {
    return world_.footprint_clear(footsteps_, foot, sole, fields_on);
  }

  /// The force fields a route's volume passes through, checked at the route planner's resolution
  /// (a walk's conditions: these must be off).
  std::vector<std::size_t> fields_crossed(const std::vector<Pose2>& path, bool holding, std::size_t grasp) {
    const walking::WalkingVolume v = holding ? holding_volume(grasp) : volume_;
    std::vector<std::size_t> out;
    const double step = free_routes_->resolution();
    for (std::size_t f = 0; f < field_count(); ++f) {
      world_.probe.set_object_enabled(world_.probe_fields[f], true);
      bool hit = false;
      for (std::size_t i = 0; i + 1 < path.size() && !hit; ++i) {
        const Pose2 p = path[i], q = path[i + 1];
        const int n = std::max(1, static_cast<int>(std::ceil(std::hypot(q.x - p.x, q.y - p.y) / step)) +
                                      static_cast<int>(std::ceil(std::abs(angle_difference(p.yaw, q.yaw)) / step)));
        for (int k = 0; k <= n && !hit; ++k) {
          const double s = static_cast<double>(k) / n;
          const Pose2 x{p.x + s * (q.x - p.x), p.y + s * (q.y - p.y), wrap_angle(p.yaw + s * angle_difference(p.yaw, q.yaw))};
          hit = world_.probe.shape_hits_world(v.body.box, walking::WalkingVolume::world_T(x, v.body)) ||
                (v.held && world_.probe.shape_hits_world(v.held->box, walking::WalkingVolume::world_T(x, *v.held)));
        }
      }
      world_.probe.set_object_enabled(world_.probe_fields[f], false);
      if (hit) out.push_back(f);
    }
    return out;
  }

 private:
  std::optional<std::size_t> fail(std::uint64_t& counter) {
    ++counter;
    return std::nullopt;
  }

  std::size_t add_stance(const Pose2& base) {
    rec_.stances.push_back({base});
    return rec_.stances.size() - 1;
  }

  void build_records() {
    add_stance(sc_.robot.start);
    const auto index_of = [](const auto& v, const std::string& name) {
      for (std::size_t i = 0; i < v.size(); ++i)
        if (v[i].name == name) return i;
      return static_cast<std::size_t>(-1);
    };
    for (std::size_t i = 0; i < sc_.objects.size(); ++i) {
      const io::ObjectSpec& o = sc_.objects[i];
      const std::size_t t = index_of(sc_.tables, o.on);
      ObjectPose p;
      p.object = i;
      p.table = t;
      p.world_T_object = io::object_world_pose(sc_.tables[t], o);
      p.yaw = planar_of(p.world_T_object).yaw;
      rec_.poses.push_back(p);
      initial_pose_.push_back(rec_.poses.size() - 1);
      regions_of_.push_back(robot_->box_grasp_regions(o.size));
      HTAMP_CHECK(!regions_of_.back().empty(), "the robot has no grasp region for object \"" + o.name + "\"");
      grasps_of_.emplace_back();
    }
    wiring_.assign(2 * sc_.buttons.size(), {});
    for (const auto& w : sc_.wiring) {
      const std::size_t k = index_of(sc_.buttons, w.button);
      for (const bool down : {true, false}) {
        const io::WiringEffect& e = down ? w.press_down : w.press_release;
        auto& out = wiring_[2 * k + (down ? 0 : 1)];
        for (const auto& f : e.enable) out.push_back({index_of(sc_.force_fields, f), true});
        for (const auto& f : e.disable) out.push_back({index_of(sc_.force_fields, f), false});
      }
    }
    for (const auto& [object, table] : sc_.goal.objects)
      goal_tables_.push_back({index_of(sc_.objects, object), index_of(sc_.tables, table)});
    for (const auto& [button, state] : sc_.goal.buttons)
      goal_buttons_.push_back({index_of(sc_.buttons, button), state == io::ButtonState::Active});
    for (const auto& [field, enabled] : sc_.goal.force_fields)
      goal_fields_.push_back({index_of(sc_.force_fields, field), enabled});
  }

  static constexpr double held_shrink = 0.0005;
  collision::HeldObject held_object(std::size_t grasp) const {
    const Grasp& g = rec_.grasps[grasp];
    collision::HeldObject h;
    // The held block rests on its table and touches the fingers at the grasp: checked 0.5 mm
    // smaller on every side (the validator allows 1 mm), everything else is exact.
    h.shape = collision::Box{(sc_.objects[g.object].size - Vector3::Constant(2 * held_shrink)).eval()};
    h.frame = palm_;
    h.frame_T_object = g.palm_T_object;
    h.allowed_frames = contact_frames_;  // the validator's set: the hand's body and the wrist body
    return h;
  }
  void attach_held(std::size_t grasp) { world_.statics.attach_object(held_object(grasp)); }
  void detach_held() { world_.statics.detach_object(); }

  bool self_collides(const Eigen::Ref<const VectorX>& q) {
    kin::forward_kinematics(robot_->model, kin_, q);
    return world_.statics.robot_hits_self(kin_.world_T_frame);
  }
  /// The full check of one configuration against the fixed world (and the held object, if any).
  bool config_collides(const VectorX& q, bool holding) {
    kin::forward_kinematics(robot_->model, kin_, q);
    return world_.statics.robot_hits_world(kin_.world_T_frame) || world_.statics.robot_hits_self(kin_.world_T_frame) ||
           (holding && (world_.statics.held_hits_world(kin_.world_T_frame) || world_.statics.held_hits_robot(kin_.world_T_frame)));
  }
  bool arm_in_world_collision(const VectorX& q, bool holding) { return config_collides(q, holding); }

  /// Lazy standing's stand-in for a pending motion: walk-ready -> target interpolated straight in
  /// the configuration (pelvis orientation by slerp), unchecked, at the standing planner's joint
  /// resolution or finer, at least 4 steps.
  std::vector<VectorX> straight_interpolation(const VectorX& a, const VectorX& b) const {
    const Index nb = kin::floating_base_nq;
    const double joint = (b.tail(b.size() - nb) - a.tail(a.size() - nb)).cwiseAbs().maxCoeff();
    const int n = std::max(4, static_cast<int>(std::ceil(joint / params_.standing.max_joint_step)));
    const Quaternion qa = kin::base_quaternion(a).normalized(), qb = kin::base_quaternion(b).normalized();
    std::vector<VectorX> out;
    out.reserve(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      VectorX q = a + s * (b - a);
      const Quaternion r = qa.slerp(s, qb);
      q[3] = r.x();
      q[4] = r.y();
      q[5] = r.z();
      q[6] = r.w();
      out.push_back(std::move(q));
    }
    return out;
  }

  /// Makes `trajectory` m's motion: the force fields it passes through and the sphere that holds
  /// every frame of it (forward kinematics once per configuration; the frames are not kept).
  void record_motion(Manipulation& m, std::vector<VectorX> trajectory, std::size_t grasp, bool holding) {
    Vector3 lo = Vector3::Constant(1e9), hi = Vector3::Constant(-1e9);
    if (holding) world_.probe.attach_object(held_object(grasp));
    std::vector<bool> hit(field_count(), false);
    const std::span<const Isometry3> frames(kin_.world_T_frame);
    for (const VectorX& q : trajectory) {
      kin::forward_kinematics(robot_->model, kin_, q);
      for (const auto& T : frames) {
        lo = lo.cwiseMin(T.translation());
        hi = hi.cwiseMax(T.translation());
      }
      for (std::size_t f = 0; f < field_count(); ++f) {
        if (hit[f]) continue;
        world_.probe.set_object_enabled(world_.probe_fields[f], true);
        hit[f] = world_.probe.robot_hits_world(frames) || (holding && world_.probe.held_hits_world(frames));
        world_.probe.set_object_enabled(world_.probe_fields[f], false);
      }
    }
    m.trajectory = std::move(trajectory);
    if (holding) world_.probe.detach_object();
    for (std::size_t f = 0; f < field_count(); ++f)
      if (hit[f]) m.fields_hit.push_back(f);
    // Frame origins bound the links to within the largest link's reach from its frame, and a held
    // block to within its own reach from the palm.
    double reach = link_reach_;
    if (holding) {
      const Grasp& g = rec_.grasps[grasp];
      reach = std::max(reach, g.palm_T_object.translation().norm() + 0.5 * sc_.objects[g.object].size.norm());
    }
    m.reach_center = 0.5 * (lo + hi);
    m.reach_radius = 0.5 * (hi - lo).norm() + reach;
  }

  /// A pick's approach and a place's depart move the body while the object stands free at its
  /// pose: every link clears it, the hand excepted only while the palm is within
  /// `contact_reach` of the grasp (the validator's rule, with a 1 cm tighter reach and the
  /// object's full size where the validator shrinks it by 1 mm).
  bool clears_manipulated_object(const std::vector<VectorX>& path, const Manipulation& m) {
    const double contact_reach = params_.contact_reach;
    const collision::ObjectId id = world_.probe_objects[m.subject];
    world_.probe.set_object_pose(id, rec_.poses[m.pose].world_T_object);
    world_.probe.set_object_enabled(id, true);
    bool clear = true;
    const std::vector<Isometry3>& frames = kin_.world_T_frame;
    for (const VectorX& q : path) {
      kin::forward_kinematics(robot_->model, kin_, q);
      const bool at_grasp =
          (frames[static_cast<std::size_t>(palm_)].translation() - m.world_T_palm.translation()).norm() <= contact_reach;
      for (const collision::LinkGeometry& l : robot_->geometry.links) {
        if (at_grasp && std::find(contact_frames_.begin(), contact_frames_.end(), l.frame) != contact_frames_.end())
          continue;
        if (world_.probe.shape_hits_world(l.shape, frames[static_cast<std::size_t>(l.frame)] * l.frame_T_shape)) {
          clear = false;
          break;
        }
      }
      if (!clear) break;
    }
    world_.probe.set_object_enabled(id, false);
    return clear;
  }

  // The walking volume, with the held object when holding, as it stands in the walk-ready pose.
  walking::WalkingVolume holding_volume(std::size_t grasp) const {
    kin::Data d(robot_->model);
    kin::forward_kinematics(robot_->model, d, robot_->walk_ready_q);
    const Isometry3 base_T_object = kin::frame_placement(robot_->model, d, palm_) * rec_.grasps[grasp].palm_T_object;
    return walking::with_held_object(volume_, base_T_object, collision::Box{sc_.objects[rec_.grasps[grasp].object].size});
  }

  bool walk(const Pose2& a, const Pose2& b, bool holding, std::size_t grasp, const StopCondition& stop, Rng& rng,
            std::vector<Pose2>& path) {
    if (holding) {
      holding_routes_->set_volume(holding_volume(grasp));
      if (params_.strategy == RouteStrategy::Star) {
        // The empty-handed star route, if the held object clears it too.
        std::vector<Pose2> star;
        if (free_routes_->plan_via_star(rec_.stances[0].base, a, b, stop, rng, star).solved() &&
            holding_routes_->check_route(star)) {
          path = std::move(star);
          return true;
        }
      }
      return holding_routes_->plan(a, b, stop, rng, path).solved();
    }
    if (params_.strategy == RouteStrategy::Star)
      return free_routes_->plan_via_star(rec_.stances[0].base, a, b, stop, rng, path).solved();
    return free_routes_->plan(a, b, stop, rng, path).solved();
  }

  // The disc test of the world with `fields_on` (humanoid/disc_reach.hpp), made once per field state.
  const DiscReach& disc_reach(const std::vector<bool>& fields_on) {
    auto it = disc_reach_.find(fields_on);
    if (it != disc_reach_.end()) return it->second;
    return disc_reach_.emplace(fields_on, DiscReach(sc_.room, floor_footprints(fields_on), disc_radius())).first->second;
  }

  // The disc's shortest paths in the world with `fields_on` (humanoid/disc_reach.hpp), per field state.
  DiscDistance& disc_distance(const std::vector<bool>& fields_on) {
    auto it = disc_distance_.find(fields_on);
    if (it == disc_distance_.end())
      it = disc_distance_.emplace(fields_on, DiscDistance(sc_.room, floor_footprints(fields_on), disc_radius())).first;
    return it->second;
  }
  // What stands on the floor with `fields_on`: obstacles, tables, the fields that are on.
  std::vector<io::Rect2> floor_footprints(const std::vector<bool>& fields_on) const {
    std::vector<io::Rect2> footprints;
    for (const auto& o : sc_.obstacles) footprints.push_back(io::footprint(o));
    for (const auto& t : sc_.tables) footprints.push_back(io::footprint(t));
    for (std::size_t m = 0; m < field_count(); ++m)
      if (fields_on[m]) footprints.push_back(io::footprint(sc_.force_fields[m]));
    return footprints;
  }
  // The disc the walking box covers at any heading (humanoid/disc_reach.hpp).
  double disc_radius() const { return 0.5 * std::min(volume_.body.box.size.x(), volume_.body.box.size.y()); }

  // Runs f(planner) with the fields world as one state has it (`fields_on`) and the route planner of
  // that world for the walk (the held object's volume when holding); then every field is on again
  // and the stars' edges, planned in the other world, are forgotten.
  template <class F>
  auto in_world_of_state(const std::vector<bool>& fields_on, bool holding, std::size_t grasp, F&& f) {
    for (std::size_t m = 0; m < field_count(); ++m) world_.with_fields.set_object_enabled(world_.field_ids[m], fields_on[m]);
    field_routes_->clear_roadmap();
    field_holding_routes_->clear_roadmap();
    fields_set_by_state_ = true;
    auto& planner = holding ? *field_holding_routes_ : *field_routes_;
    if (holding) planner.set_volume(holding_volume(grasp));
    const auto result = f(planner);
    fields_set_by_state_ = false;
    for (std::size_t m = 0; m < field_count(); ++m) world_.with_fields.set_object_enabled(world_.field_ids[m], true);
    field_routes_->clear_roadmap();
    field_holding_routes_->clear_roadmap();
    return result;
  }

  bool walk_avoiding_fields(const Pose2& a, const Pose2& b, bool holding, std::size_t grasp, const StopCondition& stop,
                            Rng& rng, std::vector<Pose2>& path) {
    if (params_.strategy == RouteStrategy::Star && !fields_set_by_state_) {
      // Through the star of the all-fields world: a stance the fields shut off from the start
      // fails once and is then answered from the star's memory of failed edges. A held object
      // only adds to the volume, so its routes are the empty-handed ones that it also clears.
      std::vector<Pose2> star;
      if (!field_routes_->plan_via_star(rec_.stances[0].base, a, b, stop, rng, star).solved()) return false;
      if (!holding) {
        path = std::move(star);
        return true;
      }
      field_holding_routes_->set_volume(holding_volume(grasp));
      if (field_holding_routes_->check_route(star)) {
        path = std::move(star);
        return true;
      }
      return field_holding_routes_->plan(a, b, stop, rng, path).solved();
    }
    auto& planner = holding ? *field_holding_routes_ : *field_routes_;
    if (holding) planner.set_volume(holding_volume(grasp));
    return planner.plan(a, b, stop, rng, path).solved();
  }

  io::Scenario sc_;
  GeometryParams params_;
  const R* robot_;
  const ik::SeedStore* seeds_;  ///< params_.seeds or the robot's
  kin::Data kin_;
  ik::WholeBodyIkData<kin::Model> ik_;
  ik::HierarchyFallbackData ik_fallback_;  // the fixed-feet solve's prioritized fallback
  ScenarioWorld<Backend> world_;
  walking::FootstepParams footsteps_;
  double link_reach_ = 0;  ///< link_reach(robot.geometry)
  Side hand_side_ = Side::left;
  Index palm_ = 0;
  std::vector<Index> contact_frames_;  ///< hand links that may touch the grasped object near the grasp
  walking::WalkingVolume volume_;
  // Empty-handed routes (star) in the fixed world and with every field on (star: whether a way
  // around the fields exists is answered once per stance), and holding routes in both worlds.
  std::unique_ptr<walking::RoutePlanner<Backend>> free_routes_, field_routes_, holding_routes_, field_holding_routes_;
  std::unique_ptr<walking::StandingPlanner<typename R::LegIk, Backend>> standing_;
  std::unique_ptr<WorkerTeam> team_;  // set_threads
  Records rec_;
  std::vector<std::size_t> initial_pose_;
  std::vector<GraspRegions> regions_of_;  ///< per object: the hand's grasp regions, in its frame
  std::vector<std::vector<std::size_t>> grasps_of_;  ///< per object: its grasps, the last one open or made
  std::vector<std::vector<std::pair<std::size_t, bool>>> wiring_;
  std::vector<std::pair<std::size_t, std::size_t>> goal_tables_;
  std::vector<std::pair<std::size_t, bool>> goal_buttons_, goal_fields_;
  SamplerCounters counters_;
  std::vector<std::vector<int>> edges_;
  std::map<std::vector<bool>, DiscReach> disc_reach_;  // per field state
  std::map<std::vector<bool>, DiscDistance> disc_distance_;  // per field state
  std::set<std::array<std::size_t, 3>> no_way_around_;  // (from, to, grasp): the fields cannot be avoided
  bool fields_set_by_state_ = false;
  using WalkKey = std::tuple<double, double, double, double, double, double, bool, std::size_t, std::vector<bool>>;
  std::map<WalkKey, std::vector<Pose2>> best_walks_;  // remember_walks
  bool remember_walks_ = false;
  bool lazy_allowed_ = true;  ///< false while sample_manipulation_among plans after the search  ///< world_.with_fields holds one state's fields (deferred), not all of them
};

}  // namespace htamp::humanoid

