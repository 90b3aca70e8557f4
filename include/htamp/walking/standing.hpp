#pragma once
// Standing trajectories (section IV-B): whole-body motions with both feet fixed, from a walk-ready
// configuration to a grasp or press configuration (and back: reverse the list).
//
// Planning coordinates: the upper-body joints (every 1-dof joint not in a leg) and the pelvis
// pose (position scaled by max_joint_step / max_pelvis_step, rotation vector relative to the start
// pelvis orientation). A point in them is projected onto the manifold of balanced, feet-fixed
// configurations: the legs by the closed-form leg IK to the fixed soles (exact), then, if the CoM is
// not inside the support polygon by the margin, a few pelvis-translation steps toward the polygon's
// centroid (legs re-solved each time) or failure. Every projected configuration passes
// ik::check_stance_constraints (soles, balance, limits) and the collision checks (links vs world,
// self-collision, the held object vs world and robot) of the caller's backend.
// The straight path in planning coordinates is tried first; when it fails, a constrained
// RRT-connect in the same coordinates (each state projected and checked) finds another.
//
// Resolution of the output: between consecutive configurations every joint (legs included) moves at
// most max_joint_step (0.05 rad), the pelvis at most max_pelvis_step (0.01 m) and max_pelvis_turn
// (0.02 rad) in rotation; each configuration is checked, so the motion between them is checked at
// that resolution.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "htamp/collision/concepts.hpp"
#include "htamp/config.hpp"
#include "htamp/constraints/support_polygon.hpp"
#include "htamp/constraints/tsr.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/core/random.hpp"
#include "htamp/core/status.hpp"
#include "htamp/core/stop.hpp"
#include "htamp/core/workers.hpp"
#include "htamp/ik/analytic_limb_ik.hpp"
#include "htamp/ik/stance_check.hpp"
#include "htamp/kinematics/algorithms.hpp"
#include "htamp/kinematics/floating_base.hpp"
#include "htamp/kinematics/model.hpp"
#include "htamp/planning/motion_validator.hpp"
#include "htamp/planning/rrt/rrt_connect.hpp"
#include "htamp/planning/simplify.hpp"
#include "htamp/planning/spaces/real_vector_space.hpp"
#include "htamp/walking/concepts.hpp"
#include "htamp/walking/standing_params.hpp"
#include "htamp/walking/walking_volume.hpp"

namespace htamp::walking {

/// A stance leg: its closed-form IK (from `base_frame`, the pelvis, to `sole_frame`) and the sole's
/// contact rectangle in the sole frame.
template <ik::analytic_limb_ik Leg>
struct StandingLeg {
  const Leg* ik = nullptr;
  Index base_frame = 0;
  Index sole_frame = 0;
  constraints::SoleRectangle sole;
};

struct StandingResult {
  Status status = Status::NoSolution;  ///< Solved, InvalidStart, InvalidGoal, SolesDiffer or NoSolution
  std::vector<VectorX> path;  ///< q_from, ..., q_to (whole-body configurations)
  bool used_rrt = false;
  /// plan(..., allow_rrt = false) only: the straight path is blocked and the constrained
  /// RRT-connect was not run (the caller may run it later: plan() with the same ends).
  bool straight_blocked = false;
  std::size_t projections = 0;  ///< projections made (each one state check)
  std::string failure;          ///< what failed, for messages
  bool ok() const { return status == Status::Solved; }
};

/// Projects configurations onto the balanced, feet-fixed manifold of two (or more) fixed soles.
/// Holds its buffers; no allocation per projection. One per thread.
template <ik::analytic_limb_ik Leg>
class FeetFixedProjector {
 public:
  FeetFixedProjector(const kin::Model& model, std::vector<StandingLeg<Leg>> legs,
                     const StandingParams& params = {})
      : model_(&model), legs_(std::move(legs)), params_(params), data_(model) {
    HTAMP_CHECK(model.has_floating_base(), "FeetFixedProjector: needs a floating-base model");
    HTAMP_CHECK(!legs_.empty() && legs_.size() <= 4, "FeetFixedProjector: 1 to 4 legs");
    constraints_.tolerances = params.tolerances;
    for (const StandingLeg<Leg>& l : legs_)
      constraints_.feet.push_back({l.sole_frame, constraints::TaskSpaceRegion{}, l.sole});
  }

  /// Fixes the soles where they are in q.
  void set_soles_from(const Eigen::Ref<const VectorX>& q) {
    kin::forward_kinematics(*model_, data_, q);
    for (std::size_t i = 0; i < legs_.size(); ++i)
      world_T_sole_[i] = kin::frame_placement(*model_, data_, legs_[i].sole_frame);
    update_constraints();
  }
  /// Fixes the soles at the given poses (in leg order).
  void set_soles(std::span<const Isometry3> world_T_soles) {
    HTAMP_CHECK(world_T_soles.size() == legs_.size(), "FeetFixedProjector: one pose per leg");
    for (std::size_t i = 0; i < legs_.size(); ++i) world_T_sole_[i] = world_T_soles[i];
    update_constraints();
  }
  const Isometry3& world_T_sole(std::size_t i) const { return world_T_sole_[i]; }
  const ik::StanceConstraints& constraints() const { return constraints_; }
  const std::vector<StandingLeg<Leg>>& legs() const { return legs_; }
  kin::Data& data() { return data_; }

  /// q's pelvis and upper body kept (the pelvis translated if balance needs it), legs solved to
  /// the fixed soles (nearest q's current legs). false when a leg cannot reach or the CoM cannot
  /// be brought inside the polygon; q is then partly modified.
  bool project(Eigen::Ref<VectorX> q) {
    if (!solve_legs(q)) return false;
    const double want = -(params_.tolerances.com_margin + params_.balance_extra);
    for (int it = 0;; ++it) {
      kin::forward_kinematics(*model_, data_, q);
      const Vector3& com = kin::center_of_mass(*model_, data_);
      const double sd = constraints::signed_distance(polygon_, com.head<2>()).distance;
      if (sd <= -params_.tolerances.com_margin) return true;  // balanced: left as it is
      if (it >= params_.balance_iterations) return false;
      // Move the pelvis toward the centroid by what is missing (times the gain: the CoM follows
      // the pelvis by less, since the legs stay partly behind).
      const Vector2 to_c = centroid_ - com.head<2>();
      const double n = to_c.norm();
      if (n < 1e-12) return false;
      q.template head<2>() += params_.balance_gain * (sd - want) / n * to_c;
      if (!solve_legs(q)) return false;
    }
  }

  /// The stance check of ik/stance_check.hpp against the fixed soles (runs FK on data()).
  ik::StanceReport check(const Eigen::Ref<const VectorX>& q) {
    return ik::check_stance_constraints(*model_, data_, constraints_, q);
  }
  /// check() of the configuration project() just returned true for: data() already holds its FK.
  ik::StanceReport check_projected(const Eigen::Ref<const VectorX>& q) {
    return ik::check_stance_constraints_after_fk(*model_, data_, constraints_, q);
  }

 private:
  void update_constraints() {
    std::array<Isometry3, 4> poses;
    std::array<constraints::SoleRectangle, 4> rects;
    for (std::size_t i = 0; i < legs_.size(); ++i) {
      constraints_.feet[i].region =
          constraints::make_tsr(world_T_sole_[i], Isometry3::Identity(), constraints::Bounds::Zero());
      poses[i] = world_T_sole_[i];
      rects[i] = legs_[i].sole;
    }
    polygon_ = constraints::support_polygon(std::span<const Isometry3>(poses.data(), legs_.size()),
                                            std::span<const constraints::SoleRectangle>(rects.data(), legs_.size()));
    centroid_ = constraints::centroid(polygon_);
  }
  // The leg IK needs only each leg's base frame, which the legs do not move: its chain
  // placement, not a whole-body FK pass (one FK per projection then remains, in project()).
  bool solve_legs(Eigen::Ref<VectorX> q) {
    for (std::size_t i = 0; i < legs_.size(); ++i) {
      const Leg& leg = *legs_[i].ik;
      const auto idx = leg.q_indices();
      typename Leg::Configuration seed, sol;
      for (int k = 0; k < Leg::num_joints; ++k) seed[k] = q[idx[static_cast<std::size_t>(k)]];
      const Isometry3 base_T_sole =
          kin::chain_placement(*model_, q, legs_[i].base_frame).inverse() * world_T_sole_[i];
      if (!leg.solve_nearest(base_T_sole, seed, sol)) return false;
      for (int k = 0; k < Leg::num_joints; ++k) q[idx[static_cast<std::size_t>(k)]] = sol[k];
    }
    return true;
  }

  const kin::Model* model_;
  std::vector<StandingLeg<Leg>> legs_;
  StandingParams params_;
  kin::Data data_;
  std::array<Isometry3, 4> world_T_sole_{};
  ik::StanceConstraints constraints_;
  constraints::SupportPolygon polygon_;
  Vector2 centroid_ = Vector2::Zero();
};

/// Plans standing trajectories with the feet fixed. Holds the projector, buffers and the fallback
/// planner's coordinates; the backend (robot geometry set, held object attached by the caller) is
/// held by reference. One per thread; with set_team, the fallback planner's state checks run on
/// the team (a projector per worker; the backend's queries are const), with the same answers.
template <ik::analytic_limb_ik Leg, collision::collision_backend B>
class StandingPlanner {
 public:
  using State = VectorX;  // planning coordinates

  StandingPlanner(const kin::Model& model, std::vector<StandingLeg<Leg>> legs, const B& backend,
                  const StandingParams& params = {})
      : model_(&model), backend_(&backend), params_(params), proj_(model, std::move(legs), params),
        q_(model.nq()) {
    HTAMP_CHECK(params.max_joint_step > 0 && params.max_pelvis_step > 0 && params.max_pelvis_turn > 0,
                "StandingPlanner: steps must be positive");
    pelvis_scale_ = params.max_joint_step / params.max_pelvis_step;
    std::vector<bool> is_leg(static_cast<std::size_t>(model.nq()), false);
    for (const StandingLeg<Leg>& l : proj_.legs())
      for (Index i : l.ik->q_indices()) is_leg[static_cast<std::size_t>(i)] = true;
    for (kin::JointId j = 1; j < model.njoints(); ++j) {
      const kin::Joint& jt = model.joint(j);
      if (jt.nq == 1 && !is_leg[static_cast<std::size_t>(jt.idx_q)]) upper_.push_back(jt.idx_q);
    }
    dim_ = static_cast<Index>(upper_.size()) + 6;
    sa_.resize(dim_);
    sb_.resize(dim_);
  }

  /// The team the constrained RRT-connect's edge checks (and its shortcuts') run on; nullptr: the
  /// calling thread alone. The team must outlive the planner's calls and serve one call at a time.
  void set_team(WorkerTeam* team) {
    team_ = team && team->size() > 1 ? team : nullptr;
    helpers_.clear();
    if (team_)
      for (std::size_t w = 1; w < team_->size(); ++w) helpers_.push_back({proj_, VectorX(model_->nq())});
  }

  /// Objects the robot may touch (e.g. the object being grasped, the pressed button).
  void set_ignore(std::span<const collision::ObjectId> ignore) { ignore_.assign(ignore.begin(), ignore.end()); }
  const StandingParams& params() const { return params_; }
  FeetFixedProjector<Leg>& projector() { return proj_; }

  /// Fixes the soles where they are in q for valid() (plan() does this with its q_from).
  void set_soles_from(const Eigen::Ref<const VectorX>& q) { proj_.set_soles_from(q); }

  /// The whole check of one configuration against the current soles: stance (soles, balance,
  /// limits) and collisions (links vs world, self, held object).
  bool valid(const Eigen::Ref<const VectorX>& q) {
    return proj_.check(q).ok() && collision_free();  // check() leaves FK of q in proj_.data()
  }
  /// valid() of a configuration project_state() just returned true for (no second FK pass).
  bool valid_projected(const Eigen::Ref<const VectorX>& q) { return proj_.check_projected(q).ok() && collision_free(); }

  /// A standing trajectory q_from -> q_to with the soles of q_from fixed (q_to must have the same
  /// soles to the check's tolerance). Both ends must pass valid(). Straight projected path first,
  /// then the constrained RRT-connect (within `stop`), both at the stated resolution. With
  /// `allow_rrt` false a blocked straight path ends the call (`straight_blocked`): the ends are
  /// checked and the cheap case answered, the expensive one left to a later call.
  StandingResult plan(const Eigen::Ref<const VectorX>& q_from, const Eigen::Ref<const VectorX>& q_to,
                      const StopCondition& stop, Rng& rng, bool allow_rrt = true) {
    StandingResult r;
    projections_ = 0;
    proj_.set_soles_from(q_from);
    if (!helpers_.empty()) {
      std::array<Isometry3, 4> soles;
      for (std::size_t i = 0; i < proj_.legs().size(); ++i) soles[i] = proj_.world_T_sole(i);
      for (Helper& h : helpers_) {
        h.proj.set_soles(std::span<const Isometry3>(soles.data(), proj_.legs().size()));
        h.projections = 0;
      }
    }
    if (!valid(q_from)) return fail(r, Status::InvalidStart, "start: " + why(q_from));
    {
      const ik::StanceReport rep = proj_.check(q_to);
      if (rep.failure == ik::StanceFailure::foot_pose)
        return fail(r, Status::SolesDiffer, "goal soles differ from the start's: " + rep.describe());
    }
    if (!valid(q_to)) return fail(r, Status::InvalidGoal, "goal: " + why(q_to));
    pelvis_R0_ = kin::base_quaternion(q_from).normalized();
    template_ = q_from;
    to_state(q_from, sa_);
    to_state(q_to, sb_);
    // Straight path.
    r.path.push_back(q_from);
    if (params_.try_straight && append_segment(sa_, q_from, sb_, q_to, r.path)) {
      r.status = Status::Solved;
      r.projections = projections();
      return r;
    }
    if (!params_.use_rrt || !allow_rrt) {
      r.straight_blocked = params_.use_rrt;
      return fail(r, Status::NoSolution, "straight path blocked");
    }
    // Constrained RRT-connect in planning coordinates.
    r.used_rrt = true;
    State lo(dim_), hi(dim_);
    bounds(sa_, sb_, lo, hi);
    plan::RealVectorSpace<> space(lo, hi);
    // Every state projected from q_from's legs (not from the state checked before): its answer is
    // a function of the state alone, the same on any worker in any order.
    auto checker = [this](const State& s, std::size_t w) { return check_state(s, w); };
    plan::TeamMotionValidator validator(space, checker, params_.max_joint_step, team_);
    plan::RrtConnect<plan::RealVectorSpace<>, decltype(validator)> rrt(space, validator, plan::RrtConnectParams{params_.rrt_range});
    const StopCondition budget = StopCondition(stop).set_max_iterations(
        std::min(stop.max_iterations(), params_.rrt_iterations));
    const auto states = rrt.plan(sa_, sb_, budget, rng);
    if (!states) return fail(r, Status::NoSolution, "straight path blocked; constrained RRT-connect found none");
    std::vector<State> sp = *states;
    plan::SimplifyParams sim;
    sim.shortcut_attempts = params_.shortcut_attempts;
    plan::simplify_path(space, validator, sp, rng, sim, stop);
    r.path.assign(1, VectorX(q_from));
    VectorX qa = q_from, qb(model_->nq());
    for (std::size_t i = 1; i < sp.size(); ++i) {
      const bool last = i + 1 == sp.size();
      if (last) {
        qb = q_to;
      } else {
        qb = r.path.back();
        if (!project_state(sp[i], qb) || !valid_projected(qb))
          return fail(r, Status::NoSolution, "RRT waypoint failed its re-check");
      }
      if (!append_segment(sp[i - 1], qa, sp[i], qb, r.path))
        return fail(r, Status::NoSolution, "RRT edge failed at the output resolution");
      qa = r.path.back();
    }
    r.status = Status::Solved;
    r.projections = projections();
    return r;
  }

  /// Largest joint change (legs included, rad) and pelvis translation (m) and rotation (rad)
  /// between two configurations.
  struct Step {
    double joint = 0, pelvis = 0, pelvis_angle = 0;
  };
  Step step_between(const Eigen::Ref<const VectorX>& a, const Eigen::Ref<const VectorX>& b) const {
    Step s;
    s.pelvis = (b.head<3>() - a.head<3>()).norm();
    s.pelvis_angle = kin::base_quaternion(a).normalized().angularDistance(
        kin::base_quaternion(b).normalized());
    s.joint = (b.tail(model_->nq() - 7) - a.tail(model_->nq() - 7)).cwiseAbs().maxCoeff();
    return s;
  }
  bool close_enough(const Eigen::Ref<const VectorX>& a, const Eigen::Ref<const VectorX>& b) const {
    const Step s = step_between(a, b);
    return s.joint <= params_.max_joint_step + 1e-12 && s.pelvis <= params_.max_pelvis_step + 1e-12 &&
           s.pelvis_angle <= params_.max_pelvis_turn + 1e-12;
  }

 private:
  StandingResult& fail(StandingResult& r, Status s, std::string why) {
    r.status = s;
    r.failure = std::move(why);
    r.path.clear();
    r.projections = projections();
    return r;
  }
  // The collision checks of the configuration whose FK proj_.data() holds.
  bool collision_free() { return collision_free(proj_.data()); }
  bool collision_free(const kin::Data& data) const {
    return !collision::robot_in_collision(*backend_, std::span<const Isometry3>(data.world_T_frame),
                                          std::span<const collision::ObjectId>(ignore_));
  }
  std::size_t projections() const {
    std::size_t n = projections_;
    for (const Helper& h : helpers_) n += h.projections;
    return n;
  }
  // The fallback planner's check of state s on worker w: projected from template_ (q_from).
  bool check_state(const State& s, std::size_t w) {
    FeetFixedProjector<Leg>& proj = w == 0 ? proj_ : helpers_[w - 1].proj;
    VectorX& q = w == 0 ? q_ : helpers_[w - 1].q;
    ++(w == 0 ? projections_ : helpers_[w - 1].projections);
    q = template_;
    return write_state(s, q) && proj.project(q) && proj.check_projected(q).ok() && collision_free(proj.data());
  }

  std::string why(const Eigen::Ref<const VectorX>& q) {
    const ik::StanceReport rep = proj_.check(q);
    if (!rep.ok()) return rep.describe();
    const auto frames = std::span<const Isometry3>(proj_.data().world_T_frame);
    const auto ign = std::span<const collision::ObjectId>(ignore_);
    if (backend_->robot_hits_world(frames, ign)) return "robot hits the world";
    if (backend_->robot_hits_self(frames)) return "robot hits itself";
    if (backend_->held_hits_world(frames, ign)) return "held object hits the world";
    return "held object hits the robot";
  }

  void to_state(const Eigen::Ref<const VectorX>& q, State& s) const {
    for (std::size_t i = 0; i < upper_.size(); ++i) s[static_cast<Index>(i)] = q[upper_[i]];
    const Index o = static_cast<Index>(upper_.size());
    s.segment<3>(o) = pelvis_scale_ * q.head<3>();
    const Quaternion d = kin::base_quaternion(q).normalized() * pelvis_R0_.conjugate();
    const Eigen::AngleAxisd aa(d);
    s.segment<3>(o + 3) = aa.axis() * aa.angle();
  }
  // Writes s into q (upper joints, pelvis) and projects; q's legs are the IK seed.
  bool project_state(const State& s, VectorX& q) {
    ++projections_;
    return write_state(s, q) && proj_.project(q);
  }
  // Writes s into q: its upper joints and pelvis (q's legs kept). Const: any worker may call it.
  bool write_state(const State& s, VectorX& q) const {
    if (q.size() != model_->nq()) q = template_;
    for (std::size_t i = 0; i < upper_.size(); ++i) q[upper_[i]] = s[static_cast<Index>(i)];
    const Index o = static_cast<Index>(upper_.size());
    q.head<3>() = s.segment<3>(o) / pelvis_scale_;
    const Vector3 w = s.segment<3>(o + 3);
    const double a = w.norm();
    const Quaternion R = (a > 1e-15 ? Quaternion(Eigen::AngleAxisd(a, w / a)) : Quaternion::Identity()) * pelvis_R0_;
    q[3] = R.x();
    q[4] = R.y();
    q[5] = R.z();
    q[6] = R.w();
    return true;
  }

  // Appends the projected states of the straight segment sa -> sb (exclusive of qa, inclusive of
  // qb) to out, refining by bisection where the projection moves too far. false on any failure.
  bool append_segment(const State& sa, const VectorX& qa, const State& sb, const VectorX& qb,
                      std::vector<VectorX>& out) {
    const double d = (sb - sa).cwiseAbs().maxCoeff();
    const int n = std::max(1, static_cast<int>(std::ceil(d / params_.max_joint_step - 1e-9)));
    VectorX prev = qa;
    State s0 = sa;
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      State s1 = k == n ? sb : State(sa + t * (sb - sa));
      VectorX q1 = prev;
      if (k == n) {
        q1 = qb;
      } else if (!project_state(s1, q1) || !valid_projected(q1)) {
        return false;
      }
      if (!refine(s0, prev, s1, q1, 0, out)) return false;
      prev = q1;
      s0 = s1;
    }
    return true;
  }
  // Appends configurations between qa and qb (excluding qa, including qb), bisecting where they
  // are not close enough.
  bool refine(const State& sa, const VectorX& qa, const State& sb, const VectorX& qb, int depth,
              std::vector<VectorX>& out) {
    if (close_enough(qa, qb)) {
      out.push_back(qb);
      return true;
    }
    if (depth >= params_.max_bisections) return false;
    State sm = 0.5 * (sa + sb);
    VectorX qm = qa;
    if (!project_state(sm, qm) || !valid_projected(qm)) return false;
    return refine(sa, qa, sm, qm, depth + 1, out) && refine(sm, qm, sb, qb, depth + 1, out);
  }

  void bounds(const State& a, const State& b, State& lo, State& hi) const {
    const VectorX& ql = model_->lower_limits();
    const VectorX& qh = model_->upper_limits();
    for (std::size_t i = 0; i < upper_.size(); ++i) {
      const Index k = static_cast<Index>(i);
      if (a[k] == b[k]) {
        lo[k] = hi[k] = a[k];  // joints the motion does not use stay put
      } else {
        lo[k] = std::max(ql[upper_[i]], std::min(a[k], b[k]) - 3.0);
        hi[k] = std::min(qh[upper_[i]], std::max(a[k], b[k]) + 3.0);
      }
    }
    const Index o = static_cast<Index>(upper_.size());
    for (int c = 0; c < 3; ++c) {
      const double m = std::min(a[o + c], b[o + c]) / pelvis_scale_, M = std::max(a[o + c], b[o + c]) / pelvis_scale_;
      const double dn = c == 2 ? params_.pelvis_z_down : params_.pelvis_xy_box;
      const double up = c == 2 ? params_.pelvis_z_up : params_.pelvis_xy_box;
      lo[o + c] = pelvis_scale_ * (m - dn);
      hi[o + c] = pelvis_scale_ * (M + up);
      lo[o + 3 + c] = std::min({a[o + 3 + c], b[o + 3 + c], -params_.pelvis_tilt});
      hi[o + 3 + c] = std::max({a[o + 3 + c], b[o + 3 + c], params_.pelvis_tilt});
    }
  }

  const kin::Model* model_;
  const B* backend_;
  StandingParams params_;
  FeetFixedProjector<Leg> proj_;
  std::vector<collision::ObjectId> ignore_;
  std::vector<Index> upper_;  // q indices of the planning joints
  Index dim_ = 0;
  double pelvis_scale_ = 5.0;
  Quaternion pelvis_R0_ = Quaternion::Identity();
  VectorX template_, q_;
  State sa_, sb_;
  std::size_t projections_ = 0;
  struct Helper {  // a worker's own projector (its Data) and configuration buffer
    FeetFixedProjector<Leg> proj;
    VectorX q;
    std::size_t projections = 0;
  };
  WorkerTeam* team_ = nullptr;
  std::vector<Helper> helpers_;  // workers 1.. of team_
};

/// A walking robot's two legs (left, right) as StandingLegs: its leg solvers, pelvis and soles.
template <walking_robot R>
std::vector<StandingLeg<typename R::LegIk>> standing_legs(const R& robot) {
  std::vector<StandingLeg<typename R::LegIk>> legs;
  for (const Side side : {Side::left, Side::right}) {
    const auto& leg = robot.limbs.legs[side == Side::left ? 0 : 1];
    HTAMP_CHECK(leg.tip_frame == robot.sole_frame(side), "standing_legs: a leg's tip frame is not its sole frame");
    legs.push_back({leg.ik, leg.base_frame, leg.tip_frame, robot.sole_rectangle(side)});
  }
  return legs;
}

/// The walk-ready posture `q_walk_ready` (its upper body and its pelvis height and offset over its
/// own soles) placed so that its soles are exactly at the given poses: the pelvis over their
/// walking base (base_of_soles), the legs by the closed-form IK, balanced by the projection.
/// The soles should be flat on a floor (z equal, roll = pitch = 0). std::nullopt when a leg cannot
/// reach or the stance check fails.
template <ik::analytic_limb_ik Leg>
std::optional<VectorX> walk_ready_at(const kin::Model& model, const std::vector<StandingLeg<Leg>>& legs,
                                     const Eigen::Ref<const VectorX>& q_walk_ready,
                                     const Isometry3& world_T_left, const Isometry3& world_T_right,
                                     const StandingParams& params = {}) {
  HTAMP_CHECK(legs.size() == 2, "walk_ready_at: two legs (left, right)");
  kin::Data data(model);
  kin::forward_kinematics(model, data, q_walk_ready);
  const Pose2 base0 = base_of_soles(kin::frame_placement(model, data, legs[0].sole_frame),
                                    kin::frame_placement(model, data, legs[1].sole_frame));
  const double z0 = 0.5 * (kin::frame_placement(model, data, legs[0].sole_frame).translation().z() +
                           kin::frame_placement(model, data, legs[1].sole_frame).translation().z());
  const Isometry3 base0_T_pelvis = base0.to_isometry(z0).inverse() *
                                   kin::frame_placement(model, data, legs[0].base_frame);
  const Pose2 base = base_of_soles(world_T_left, world_T_right);
  const double z = 0.5 * (world_T_left.translation().z() + world_T_right.translation().z());
  // The floating base is the pelvis frame's joint: place it through the pelvis frame's offset.
  const Isometry3 world_T_pelvis = base.to_isometry(z) * base0_T_pelvis;
  const Isometry3 pelvis_T_root = kin::frame_placement(model, data, legs[0].base_frame).inverse() *
                                  data.world_T_joint[0];
  const Isometry3 world_T_root = world_T_pelvis * pelvis_T_root;
  VectorX q = q_walk_ready;
  q.head<3>() = world_T_root.translation();
  const Quaternion R(world_T_root.linear());
  q[3] = R.x();
  q[4] = R.y();
  q[5] = R.z();
  q[6] = R.w();
  FeetFixedProjector<Leg> proj(model, legs, params);
  const std::array<Isometry3, 2> soles{world_T_left, world_T_right};
  proj.set_soles(soles);
  if (!proj.project(q)) return std::nullopt;
  if (!proj.check(q).ok()) return std::nullopt;
  return q;
}

/// A walking robot's walk-ready posture standing at walking base pose `base` (the soles at
/// foot_pose of its footstep parameters).
template <walking_robot R>
std::optional<VectorX> walk_ready_at(const R& robot, const Pose2& base, const StandingParams& params = {}) {
  const FootstepParams steps = robot.footstep_params();
  return walk_ready_at(robot.model, standing_legs(robot), robot.walk_ready_q,
                       foot_pose(steps, Foot::left, base).to_isometry(),
                       foot_pose(steps, Foot::right, base).to_isometry(), params);
}

}  // namespace htamp::walking
