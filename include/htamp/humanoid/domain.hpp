#pragma once
// The humanoid domain of the paper (section III) handed to HBF (task/): its state variables,
// the six action templates, the goal, and the conditional samplers that call the humanoid
// primitives (whole-body IK, standing trajectories, walking routes) through `Geometry`.
//
// State variables (paper's names):   r  robot stance        h  held object (None: hand empty)
//                                     g  grasp               o_i  pose of object i (None: held)
//                                     b_k  button k active   f_m  force field m enabled
// Templates (arguments are Values; records hold their geometry):
//   Move(q, q', route)                    con r=q, h=None, f_m=off for fields the route crosses
//   MoveHolding(q, q', j, gamma, route)   con r=q, h=j, g=gamma, the same for fields
//   Pick(q, j, gamma, p, m)               con r=q, h=None, o_j=p, o_i in collision-free-poses(m)
//   Place(q, j, gamma, p, m)              con r=q, h=j, g=gamma, o_i in collision-free-poses(m)
//   PressDown(q, k, m), PressRelease(q, k, m)
// Pick and Place carry their standing trajectories (paper, section III), so a sampled pick is
// reused from any later state where its conditions hold.

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "htamp/humanoid/records.hpp"
#include "htamp/task/domain.hpp"

namespace htamp::humanoid {

/// The lazy tests of the domain (task::TestKind values).
enum TestKinds : task::TestKind {
  test_on_table = 1,          ///< args [Table t]: the object's pose rests on table t
  test_clear_of_motion = 2,   ///< args [Manipulation m]: the object's pose is clear of m's motion
};

enum TemplateIds : task::TemplateId {
  move_template = 0, move_holding_template, pick_template, place_template, press_down_template,
  press_release_template
};

/// What the domain needs of the geometry (see humanoid/geometry.hpp for the model):
///   Records& records(); std::size_t start_stance() const;
///   object_count(), button_count(), field_count(), table_count();
///   choose_grasp(object, pose, rng), choose_place_grasp(object, rng) -> grasp index;
///   std::optional<std::size_t> initial_pose(object) const;
///   bool button_initially_active(k) const; bool field_initially_enabled(m) const;
///   wiring: fields_set_by(k, down) -> std::vector<std::pair<std::size_t, bool>>
///   goal description: goal_tables (object -> table), goal_robot_at_start, goal_buttons, goal_fields
///   samplers: sample_placement(object, table or npos, rng) -> optional<pose index>
///             sample_manipulation(type, subject, grasp, pose, ctx) -> optional<manipulation index>
///             sample_route(from, to, holding, grasp, ctx) -> optional<route index>
///   tests:    object_clear_of(manipulation, pose) -> bool
///   costs:    route_seconds(route), manipulation_seconds(manipulation) -> double (the anytime
///             bound's cost of each action: seconds to carry it out)
template <class Geometry>
class HumanoidDomain {
 public:
  using Value = humanoid::Value;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  explicit HumanoidDomain(Geometry& geometry) : geo_(&geometry) {}

  // --- variables --------------------------------------------------------------------------
  static constexpr task::VarId r = 0, h = 1, g = 2;
  task::VarId o(std::size_t i) const { return static_cast<task::VarId>(3 + i); }
  task::VarId b(std::size_t k) const { return static_cast<task::VarId>(3 + geo_->object_count() + k); }
  task::VarId f(std::size_t m) const {
    return static_cast<task::VarId>(3 + geo_->object_count() + geo_->button_count() + m);
  }

  /// Which force fields are on in a state (typed, as HbfResult::states holds them).
  std::vector<bool> fields_on(const std::vector<std::optional<Value>>& s) const {
    std::vector<bool> on(geo_->field_count());
    for (std::size_t m = 0; m < on.size(); ++m) on[m] = s[f(m)]->id == 1;
    return on;
  }

  std::vector<std::string> variables() const {
    std::vector<std::string> v{"r", "h", "g"};
    for (std::size_t i = 0; i < geo_->object_count(); ++i) v.push_back("o_" + geo_->object_name(i));
    for (std::size_t k = 0; k < geo_->button_count(); ++k) v.push_back("b_" + geo_->button_name(k));
    for (std::size_t m = 0; m < geo_->field_count(); ++m) v.push_back("f_" + geo_->field_name(m));
    return v;
  }

  /// Task requirement 10: the hand holds one object, a button is down or up, a field on or off;
  /// the red-black heuristic keeps these single-valued (stances, grasps and poses stay relaxed).
  std::vector<task::VarId> black_variables() const {
    std::vector<task::VarId> v{h};
    for (std::size_t k = 0; k < geo_->button_count(); ++k) v.push_back(b(k));
    for (std::size_t m = 0; m < geo_->field_count(); ++m) v.push_back(f(m));
    return v;
  }

  std::vector<std::optional<Value>> initial_state() const {
    std::vector<std::optional<Value>> s{Value::stance(geo_->start_stance()), std::nullopt, std::nullopt};
    for (std::size_t i = 0; i < geo_->object_count(); ++i) s.push_back(Value::pose(geo_->initial_pose(i)));
    for (std::size_t k = 0; k < geo_->button_count(); ++k)
      s.push_back(Value::flag(geo_->button_initially_active(k)));
    for (std::size_t m = 0; m < geo_->field_count(); ++m)
      s.push_back(Value::flag(geo_->field_initially_enabled(m)));
    return s;
  }

  std::vector<task::ConditionSpec<Value>> goal() const {
    std::vector<task::ConditionSpec<Value>> c;
    for (const auto& [object, table] : geo_->goal_tables())
      c.push_back(task::ConditionSpec<Value>::satisfies(o(object), test_on_table, {Value::table(table)}));
    if (geo_->goal_robot_at_start()) c.push_back(task::ConditionSpec<Value>::equals(r, Value::stance(geo_->start_stance())));
    for (const auto& [k, active] : geo_->goal_buttons())
      c.push_back(task::ConditionSpec<Value>::equals(b(k), Value::flag(active)));
    for (const auto& [m, enabled] : geo_->goal_fields())
      c.push_back(task::ConditionSpec<Value>::equals(f(m), Value::flag(enabled)));
    return c;
  }

  std::size_t hash_value(const Value& v) const {
    return (static_cast<std::size_t>(v.kind) << 32) ^ v.id;
  }

  // --- templates (con and eff; paper section III) -----------------------------------------
  std::vector<task::ActionTemplate<Value>> templates() const {
    using P = task::Parameter;
    using Body = task::ActionBody<Value>;
    Geometry* geo = geo_;
    const HumanoidDomain self = *this;
    std::vector<task::ActionTemplate<Value>> t(6);
    t[move_template] = {"move", {P{"q", "stance"}, P{"q2", "stance"}, P{"tau", "route"}},
                        [geo, self](const std::vector<Value>& a, Body& body) {
                          body.require(r, a[0]).require_none(h);
                          self.require_fields_off(geo->records().routes[a[2].id].fields_crossed, body);
                          body.assign(r, a[1]);
                          body.cost = 1.0;
                          body.bound_cost = geo->route_seconds(geo->records().routes[a[2].id]);
                        }};
    t[move_holding_template] = {
        "move_holding",
        {P{"q", "stance"}, P{"q2", "stance"}, P{"j", "object"}, P{"gamma", "grasp"}, P{"tau", "route"}},
        [geo, self](const std::vector<Value>& a, Body& body) {
          body.require(r, a[0]).require(h, a[2]).require(g, a[3]);
          self.require_fields_off(geo->records().routes[a[4].id].fields_crossed, body);
          body.assign(r, a[1]);
          body.bound_cost = geo->route_seconds(geo->records().routes[a[4].id]);
        }};
    t[pick_template] = {
        "pick",
        {P{"q", "stance"}, P{"j", "object"}, P{"gamma", "grasp"}, P{"p", "pose"}, P{"m", "manipulation"}},
        [geo, self](const std::vector<Value>& a, Body& body) {
          const std::size_t j = a[1].id;
          body.require(r, a[0]).require_none(h).require(self.o(j), a[3]);
          self.require_clear(j, a[4], body);
          self.require_fields_off(geo->records().manipulations[a[4].id].fields_hit, body);
          body.assign(h, a[1]).assign(g, a[2]).assign_none(self.o(j));
          body.bound_cost = geo->manipulation_seconds(geo->records().manipulations[a[4].id]);
        }};
    t[place_template] = {
        "place",
        {P{"q", "stance"}, P{"j", "object"}, P{"gamma", "grasp"}, P{"p", "pose"}, P{"m", "manipulation"}},
        [geo, self](const std::vector<Value>& a, Body& body) {
          const std::size_t j = a[1].id;
          body.require(r, a[0]).require(h, a[1]).require(g, a[2]);
          self.require_clear(j, a[4], body);
          self.require_fields_off(geo->records().manipulations[a[4].id].fields_hit, body);
          body.assign_none(h).assign_none(g).assign(self.o(j), a[3]);
          body.bound_cost = geo->manipulation_seconds(geo->records().manipulations[a[4].id]);
        }};
    for (const bool down : {true, false}) {
      t[down ? press_down_template : press_release_template] = {
          down ? "press_down" : "press_release",
          {P{"q", "stance"}, P{"k", "button"}, P{"m", "manipulation"}},
          [geo, self, down](const std::vector<Value>& a, Body& body) {
            const std::size_t k = a[1].id;
            body.require(r, a[0]).require_none(h).require(self.b(k), Value::flag(!down));
            self.require_clear(npos, a[2], body);
            self.require_fields_off(geo->records().manipulations[a[2].id].fields_hit, body);
            body.assign(self.b(k), Value::flag(down));
            for (const auto& [m, enabled] : geo->fields_set_by(k, down)) body.assign(self.f(m), Value::flag(enabled));
            body.bound_cost = geo->manipulation_seconds(geo->records().manipulations[a[2].id]);
          }};
    }
    return t;
  }

  // --- HBF's deferred evaluation (task/domain.hpp requirement 11) ---------------------------
  /// A manipulation sampled with its standing trajectory pending (lazy standing) is planned when
  /// the search first applies its action; walks have nothing deferred.
  task::Refinement refine(const task::ActionSpec<Value>& a, task::SampleContext& ctx) const {
    switch (a.template_id) {
      case pick_template:
      case place_template: return geo_->refine_manipulation(a.args[4].id, ctx);
      case press_down_template:
      case press_release_template: return geo_->refine_manipulation(a.args[2].id, ctx);
      default: return task::Refinement::Unchanged;
    }
  }

  // --- lazy tests -------------------------------------------------------------------------
  bool test(task::TestKind kind, const std::vector<Value>& args, const std::optional<Value>& v) const {
    const Records& rec = geo_->records();
    switch (kind) {
      case test_on_table:
        return v && v->kind == Value::Kind::Pose && rec.poses[v->id].table == args[0].id;
      case test_clear_of_motion:
        // A held object (None) moves with the hand and is checked by the motion itself.
        if (!v) return true;
        return geo_->object_clear_of(rec.manipulations[args[0].id], rec.poses[v->id]);
      default:
        return false;
    }
  }

  // --- samplers ---------------------------------------------------------------------------
  /// Which variable's value a sampler for c reads (task/domain.hpp requirement 6).
  std::optional<task::VarId> conditioned_on(const task::ConditionSpec<Value>& c) const {
    if (c.var == r) return r;                       // Move from the current stance
    if (c.var == h && c.value) return o(c.value->id);  // Pick j from where it is
    if (c.var == g && c.value) return o(geo_->records().grasps[c.value->id].object);
    if (c.var == h || c.var == g) return g;         // empty the hand: Place what the grasp holds
    return std::nullopt;
  }

  class Sampler {
   public:
    enum class Kind { Move, Pick, PlaceOnTable, PlaceClear, PlaceAt, PlaceHeld, Press, Nothing };
    Sampler(Geometry* geo, Kind kind) : geo_(geo), kind_(kind) {}

    task::SampleResult<Value> next(task::SampleContext& ctx) {
      switch (kind_) {
        case Kind::Move: return next_move(ctx);
        case Kind::Pick: return next_pick(ctx);
        case Kind::PlaceOnTable:
        case Kind::PlaceClear:
        case Kind::PlaceAt:
        case Kind::PlaceHeld: return next_place(ctx);
        case Kind::Press: return next_press(ctx);
        case Kind::Nothing: break;
      }
      return task::SampleResult<Value>::exhausted();
    }
    std::string name() const {
      switch (kind_) {
        case Kind::Move: return "move";
        case Kind::Pick: return "pick";
        case Kind::Press: return "press";
        case Kind::Nothing: return "none";
        default: return "place";
      }
    }

    // Parameters, set by make_sampler.
    std::size_t object = npos, table = npos, grasp = npos, pose = npos, stance_to = npos, stance_from = npos;
    std::size_t manipulation = npos;  // PlaceClear: the motion the new pose must clear
    std::vector<std::pair<std::size_t, bool>> presses;  // (button, down) pairs that achieve the condition

   private:
    using R = task::SampleResult<Value>;

    // Move(q0 -> q) with the hand empty or MoveHolding with a place's grasp: only the walks that
    // an action at q can follow and that can start at q0. At q, a Place follows a walk holding
    // its grasp; a Pick (also a place's reversed twin, which shares the place's stance) or a
    // press follows an empty-handed one. The hand can hold at q0 only where a Pick or Place
    // stands, never at the start or a press: a MoveHolding from there is applicable in no state,
    // and a state at such a fresh stance spent its whole sampler budget on them and was left a
    // relaxed dead end. A failed route is retried twice with new seeds.
    R next_move(task::SampleContext& ctx) {
      if (stance_from == stance_to) return R::exhausted();
      const Records& rec = geo_->records();
      if (!classified_) {
        classified_ = true;
        bool may_hold_at_from = false, empty_at_to = false;
        std::vector<std::size_t> place_grasps;
        for (const Manipulation& m : rec.manipulations) {
          const bool holds = m.type == Manipulation::Type::Pick || m.type == Manipulation::Type::Place;
          if (m.stance == stance_from && holds) may_hold_at_from = true;
          if (m.stance != stance_to) continue;
          if (m.type == Manipulation::Type::Place) place_grasps.push_back(m.grasp);
          else empty_at_to = true;
        }
        if (may_hold_at_from) walks_ = place_grasps;
        if (place_grasps.empty() || empty_at_to) walks_.push_back(npos);  // the start, a pick, a press
      }
      while (next_walk_ < walks_.size()) {
        const std::size_t gr = walks_[next_walk_++];
        const bool holding = gr != npos;
        if (auto route = geo_->sample_route(stance_from, stance_to, holding, holding ? gr : 0, ctx)) {
          if (!holding)
            return R::produced(move_template, {Value::stance(stance_from), Value::stance(stance_to), Value::route(*route)});
          return R::produced(move_holding_template,
                             {Value::stance(stance_from), Value::stance(stance_to),
                              Value::object(rec.grasps[gr].object), Value::grasp(gr), Value::route(*route)});
        }
        if (retries_++ < 2) --next_walk_;
        return R::failed();
      }
      return R::exhausted();
    }

    R next_pick(task::SampleContext& ctx) {
      if (pose == npos) return R::exhausted();  // the object is held in the evaluated state
      const std::size_t gr = grasp != npos ? grasp : geo_->choose_grasp(object, pose, ctx.rng);
      if (auto m = geo_->sample_manipulation(Manipulation::Type::Pick, object, gr, pose, ctx))
        return R::produced(pick_template, {Value::stance(geo_->records().manipulations[*m].stance),
                                           Value::object(object), Value::grasp(gr), Value::pose(pose),
                                           Value::manipulation(*m)});
      return R::failed();
    }

    R next_place(task::SampleContext& ctx) {
      std::size_t gr = grasp != npos ? grasp : geo_->choose_place_grasp(object, ctx.rng);
      std::size_t p = pose;
      if (kind_ == Kind::PlaceAt && grasp == npos) gr = geo_->choose_grasp(object, pose, ctx.rng);
      if (kind_ != Kind::PlaceAt) {
        const auto sampled = geo_->sample_placement(object, table, gr, ctx.rng);
        if (!sampled) return R::failed();
        p = *sampled;
        if (kind_ == Kind::PlaceClear &&
            !geo_->object_clear_of(geo_->records().manipulations[manipulation], geo_->records().poses[p]))
          return R::failed();
      }
      if (auto m = geo_->sample_manipulation(Manipulation::Type::Place, object, gr, p, ctx))
        return R::produced(place_template, {Value::stance(geo_->records().manipulations[*m].stance),
                                            Value::object(object), Value::grasp(gr), Value::pose(p),
                                            Value::manipulation(*m)});
      return R::failed();
    }

    R next_press(task::SampleContext& ctx) {
      if (presses.empty()) return R::exhausted();
      const auto [k, down] = presses[next_press_++ % presses.size()];
      const auto type = down ? Manipulation::Type::PressDown : Manipulation::Type::PressRelease;
      if (auto m = geo_->sample_manipulation(type, k, 0, 0, ctx)) {
        // The switch happens somewhere along the motion, so a field the press turns on must
        // clear all of it (the validator's rule); a field on before is its condition.
        const std::vector<std::size_t>& hit = geo_->records().manipulations[*m].fields_hit;
        for (const auto& [field, enabled] : geo_->fields_set_by(k, down))
          if (enabled && std::find(hit.begin(), hit.end(), field) != hit.end()) return R::failed();
        return R::produced(down ? press_down_template : press_release_template,
                           {Value::stance(geo_->records().manipulations[*m].stance), Value::button(k),
                            Value::manipulation(*m)});
      }
      return R::failed();
    }

    Geometry* geo_;
    Kind kind_;
    bool classified_ = false;
    std::vector<std::size_t> walks_;  // Move: the grasp of each walk to sample, npos for empty-handed
    int retries_ = 0;
    std::size_t next_walk_ = 0, next_press_ = 0;
  };

  Sampler make_sampler(const task::ConditionSpec<Value>& c, const std::optional<Value>* given) const {
    using K = typename Sampler::Kind;
    const Records& rec = geo_->records();
    const std::size_t nobj = geo_->object_count(), nbut = geo_->button_count();
    // r = q: walk there from the stance of the evaluated state.
    if (c.var == r) {
      Sampler s(geo_, K::Move);
      if (!c.value || !given || !*given) return Sampler(geo_, K::Nothing);
      s.stance_to = c.value->id;
      s.stance_from = (*given)->id;
      return s;
    }
    // h = j or g = gamma: pick j where it lies in the evaluated state.
    if ((c.var == h || c.var == g) && c.value) {
      Sampler s(geo_, K::Pick);
      s.object = c.var == h ? c.value->id : rec.grasps[c.value->id].object;
      if (c.var == g) s.grasp = c.value->id;
      s.pose = (given && *given) ? (*given)->id : npos;
      return s;
    }
    // h = None or g = None: put down what the evaluated state holds, anywhere.
    if (c.var == h || c.var == g) {
      if (!given || !*given) return Sampler(geo_, K::Nothing);
      Sampler s(geo_, K::PlaceHeld);
      s.grasp = (*given)->id;
      s.object = rec.grasps[s.grasp].object;
      return s;
    }
    // o_j: on a table (goal region), clear of a motion (move it out of the way), or at a pose.
    if (c.var >= 3 && c.var < 3 + nobj) {
      const std::size_t j = c.var - 3;
      if (c.is_test() && c.test == test_on_table) {
        Sampler s(geo_, K::PlaceOnTable);
        s.object = j;
        s.table = c.args[0].id;
        return s;
      }
      if (c.is_test() && c.test == test_clear_of_motion) {
        Sampler s(geo_, K::PlaceClear);
        s.object = j;
        s.manipulation = c.args[0].id;
        return s;
      }
      if (c.value) {
        Sampler s(geo_, K::PlaceAt);
        s.object = j;
        s.pose = c.value->id;
        return s;
      }
      return Sampler(geo_, K::Nothing);  // o_j = None: only a pick achieves it, sampled via h = j
    }
    // b_k = v: press it down or release it.
    if (c.var >= 3 + nobj && c.var < 3 + nobj + nbut && c.value) {
      Sampler s(geo_, K::Press);
      s.presses.push_back({c.var - 3 - nobj, c.value->id == 1});
      return s;
    }
    // f_m = v: any press whose wiring sets m to v.
    if (c.var >= 3 + nobj + nbut && c.value) {
      const std::size_t m = c.var - 3 - nobj - nbut;
      Sampler s(geo_, K::Press);
      for (std::size_t k = 0; k < nbut; ++k)
        for (const bool down : {true, false})
          for (const auto& [field, enabled] : geo_->fields_set_by(k, down))
            if (field == m && enabled == (c.value->id == 1)) s.presses.push_back({k, down});
      return s;
    }
    return Sampler(geo_, K::Nothing);
  }

 private:
  void require_fields_off(const std::vector<std::size_t>& fields, task::ActionBody<Value>& body) const {
    for (const std::size_t m : fields) body.require(f(m), Value::flag(false));
  }
  // o_i in collision-free-poses(m) for every object i but the manipulated one.
  void require_clear(std::size_t except, const Value& manipulation, task::ActionBody<Value>& body) const {
    for (std::size_t i = 0; i < geo_->object_count(); ++i)
      if (i != except && geo_->may_touch(geo_->records().manipulations[manipulation.id], i))
        body.require_test(o(i), test_clear_of_motion, {manipulation});
  }

  Geometry* geo_;
};

}  // namespace htamp::humanoid
