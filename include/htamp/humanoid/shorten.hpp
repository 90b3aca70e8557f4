#pragma once
// Post-search plan shortening: loops that differ only in where the robot stands, then needless
// actions.
//
// The search drops a loop that comes back to the very same state (task::loop_free). It keeps one
// that comes back to the same world, hand and grasp with the robot at another stance: a block put
// down and picked up again with the same grasp, a button pressed and released with only walking
// between. Such a stretch of the plan did nothing but move the robot, so one walk from where it
// began to where it ended replaces it, planned now in the world of that state (the same fields on,
// the same held object and grasp). Every step after it starts from the same state as before, so
// the rest of the plan stays applicable and reaches the same goal; the planner re-validates the
// shortened plan before it returns it.
//
// Then action elimination, the greedy pass with which classical planners post-process plans: a
// block moved out of the way of a hand that never needed it, or a button pressed to no purpose,
// is an action the rest of the plan can do without. A candidate plan drops it, joins the walks
// around it into one walk (deferred: the planner plans it when it builds the plan), and is
// replayed from the start with every condition tested again (task::Problem); it replaces the plan
// when it is applicable and reaches the goal. The planner validates the result as above.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "htamp/core/random.hpp"
#include "htamp/core/stop.hpp"
#include "htamp/humanoid/domain.hpp"
#include "htamp/task/action.hpp"
#include "htamp/task/problem.hpp"

namespace htamp::humanoid {

/// A plan as the search returns it: its steps and the state before each (then the final state).
struct TaskPlan {
  std::vector<task::ActionSpec<Value>> steps;
  std::vector<std::vector<std::optional<Value>>> states;  ///< steps.size() + 1 of them
};

inline bool is_walk(task::TemplateId t) { return t == move_template || t == move_holding_template; }

/// Two states that differ at most in the robot's stance (the grasp only counts while holding).
template <class Domain>
bool same_but_stance(const std::vector<std::optional<Value>>& a, const std::vector<std::optional<Value>>& b) {
  for (std::size_t v = 0; v < a.size(); ++v) {
    if (v == Domain::r) continue;
    if (v == Domain::g && !a[Domain::h]) continue;
    if (a[v] != b[v]) return false;
  }
  return true;
}

/// Replaces each stretch of `plan` that starts and ends in states differing only in the robot's
/// stance, and does more than walk, by one walk between the two stances (none when they are the
/// same stance); the longest stretch from each step first. A stretch whose walk has no route now
/// is kept. Returns the number of steps removed.
template <class Geometry>
std::size_t drop_stance_loops(Geometry& geo, const HumanoidDomain<Geometry>& domain, TaskPlan& plan, Rng& rng,
                              const StopCondition& stop) {
  using D = HumanoidDomain<Geometry>;
  std::size_t removed = 0;
  auto& states = plan.states;
  auto& steps = plan.steps;
  for (std::size_t i = 0; i + 1 < states.size(); ++i) {
    for (std::size_t j = states.size() - 1; j > i + 1; --j) {
      if (!same_but_stance<D>(states[i], states[j])) continue;
      bool only_walks = true;
      for (std::size_t k = i; k < j; ++k) only_walks = only_walks && is_walk(steps[k].template_id);
      if (only_walks) continue;  // already one walk once the planner joins consecutive walks
      const std::size_t from = states[i][D::r]->id, to = states[j][D::r]->id;
      const bool holding = states[i][D::h].has_value();
      const std::size_t grasp = holding ? states[i][D::g]->id : 0;
      std::vector<task::ActionSpec<Value>> walk;
      if (from != to) {
        const Clock::time_point t0 = Clock::now();
        auto waypoints = geo.plan_route_now(from, to, holding, grasp, domain.fields_on(states[i]), rng, stop);
        if (!waypoints) continue;
        std::vector<std::size_t> crossed = geo.fields_crossed(*waypoints, holding, grasp);  // its conditions
        auto& routes = geo.records().routes;
        routes.push_back(Route{from, to, holding, grasp, false, std::move(*waypoints), std::move(crossed), seconds_since(t0)});
        const Value route = Value::route(routes.size() - 1);
        if (holding)
          walk.push_back({move_holding_template,
                          {Value::stance(from), Value::stance(to), *states[i][D::h], *states[i][D::g], route}});
        else
          walk.push_back({move_template, {Value::stance(from), Value::stance(to), route}});
      }
      removed += (j - i) - walk.size();
      steps.erase(steps.begin() + static_cast<std::ptrdiff_t>(i), steps.begin() + static_cast<std::ptrdiff_t>(j));
      steps.insert(steps.begin() + static_cast<std::ptrdiff_t>(i), walk.begin(), walk.end());
      // States i+1 .. j-1 go; after the walk the state is states[j] (states[i] at the new stance).
      states.erase(states.begin() + static_cast<std::ptrdiff_t>(i + 1),
                   states.begin() + static_cast<std::ptrdiff_t>(j + (walk.empty() ? 1 : 0)));
      break;
    }
  }
  return removed;
}

namespace detail_shorten {

/// The stance a manipulation or press stands at (its first argument); walks have none.
inline std::size_t stance_of(const task::ActionSpec<Value>& step) { return step.args[0].id; }

/// `steps` without the steps marked in `drop`, replayed from the start. The walks between two
/// kept actions become one deferred walk where the robot no longer arrives where the next action
/// stands. A Pick or Place whose motion now meets an object that stayed where it was is taken
/// from the motions already drawn for it, else drawn again (up to `resamples` draws, from any
/// stance, around the objects that stay; once per motion and arrangement of objects, `drawn`).
/// nullopt when a motion has no clear draw or the result does not replay to the goal.
template <class Geometry>
std::optional<TaskPlan> without(Geometry& geo, const HumanoidDomain<Geometry>& domain,
                                task::Problem<HumanoidDomain<Geometry>>& problem, const TaskPlan& plan,
                                const std::vector<char>& drop, int resamples, std::set<std::vector<std::size_t>>& drawn,
                                Rng& rng, const StopCondition& stop) {
  using D = HumanoidDomain<Geometry>;
  std::vector<task::ActionSpec<Value>> kept;
  for (std::size_t i = 0; i < plan.steps.size(); ++i)
    if (!drop[i]) kept.push_back(plan.steps[i]);
  auto oracle = problem.oracle();
  task::State s = problem.initial_state();
  TaskPlan out;
  out.states.push_back(problem.typed(s));
  const auto take = [&](const task::ActionSpec<Value>& step) {
    const task::ActionInstance a = problem.instantiate(step);
    if (!task::applicable(a, s, oracle)) return false;
    s = task::apply(a, std::move(s));
    out.steps.push_back(step);
    out.states.push_back(problem.typed(s));
    return true;
  };
  // Whether `step` applies once the robot has walked to its stance (every condition but r's).
  const auto applies_there = [&](const task::ActionSpec<Value>& step) {
    const task::ActionInstance a = problem.instantiate(step);
    for (const task::Condition& c : a.con)
      if (c.var != D::r && !task::holds(c, s, oracle)) return false;
    return true;
  };
  // The next kept action that is not a walk, made applicable where it can be: a Pick drawn again
  // with its grasp or a fresh one (then the Place that follows is drawn again too), a Place with
  // the grasp the hand holds.
  const auto make_fit = [&](task::ActionSpec<Value>& step) {
    if (applies_there(step)) return true;
    const auto t = step.template_id;
    if (t != pick_template && t != place_template) return false;
    const Manipulation m = geo.records().manipulations[step.args[4].id];
    const auto& now = out.states.back();
    // A Pick picks the object from where it is now (it may not have been moved there).
    const auto& at = now[domain.o(m.subject)];
    const std::size_t pose = t == pick_template && at ? at->id : m.pose;
    const auto redrawn_with = [&](std::size_t index) {
      const Manipulation& c = geo.records().manipulations[index];
      task::ActionSpec<Value> redrawn = step;
      redrawn.args[0] = Value::stance(c.stance);
      redrawn.args[2] = Value::grasp(c.grasp);
      redrawn.args[3] = Value::pose(c.pose);
      redrawn.args[4] = Value::manipulation(index);
      return redrawn;
    };
    const auto fits = [&](std::size_t index) {
      task::ActionSpec<Value> redrawn = redrawn_with(index);
      if (!applies_there(redrawn)) return false;
      step = std::move(redrawn);
      return true;
    };
    // First the motions already drawn for it (the search drew many), then new ones.
    const auto& records = geo.records().manipulations;
    for (std::size_t index = 0, n = records.size(); index < n; ++index) {
      const Manipulation& c = records[index];
      if (c.type != m.type || c.subject != m.subject || c.pose != pose || geo.records().grasps[c.grasp].open) continue;
      if (t == place_template && now[D::g] && c.grasp != now[D::g]->id) continue;
      if (c.infeasible) continue;
      if (c.pending) {
        // Lazy standing: a motion the search never applied. Its stand-in is tested first (it
        // answers optimistically), then the motion is planned and tested again.
        const task::ActionSpec<Value> redrawn = redrawn_with(index);
        if (!applies_there(redrawn)) continue;
        task::SampleContext ctx{rng, stop};
        if (geo.refine_manipulation(index, ctx) == task::Refinement::Infeasible) continue;
        problem.forget_tests_of(problem.instantiate(redrawn).args);
      }
      if (fits(index)) return true;
    }
    // The objects that stay where they are, as (object, pose): new motions are drawn once for a
    // motion and this arrangement, with these objects as obstacles so that they keep clear of them.
    std::vector<std::pair<std::size_t, std::size_t>> staying;
    for (std::size_t i = 0; i < geo.object_count(); ++i)
      if (i != m.subject && now[domain.o(i)]) staying.emplace_back(i, now[domain.o(i)]->id);
    std::vector<std::size_t> key{static_cast<std::size_t>(m.type), m.subject, pose};
    for (const auto& [object, where] : staying) key.insert(key.end(), {object, where});
    if (!drawn.insert(std::move(key)).second) return false;
    // Where the motion's target meets an object that stays, the hand cannot end there with this
    // grasp from any stance: a Place is not drawn again, a Pick only with fresh grasps, twice.
    Manipulation target = m;
    if (!target.trajectory.empty()) target.trajectory.erase(target.trajectory.begin(), target.trajectory.end() - 1);
    const bool blocked = std::any_of(staying.begin(), staying.end(), [&](const auto& stays) {
      return !geo.object_clear_of(target, geo.records().poses[stays.second]);
    });
    if (blocked && t == place_template) return false;
    const int draws = blocked ? std::min(resamples, 2) : resamples;
    for (int k = 0; k < draws && !stop.should_stop(); ++k) {
      std::size_t grasp = m.grasp;
      if (t == place_template && now[D::g]) grasp = now[D::g]->id;
      else if (t == pick_template && (blocked || k % 2 == 1)) grasp = geo.choose_grasp(m.subject, pose, rng);
      task::SampleContext ctx{rng, stop};
      const auto again = geo.sample_manipulation_among(m.type, m.subject, grasp, pose, ctx, staying);
      if (again && fits(*again)) return true;
    }
    return false;
  };
  // One walk from where the robot stands to stance `to`, deferred: planned below once the whole
  // plan replays (in a state with a field on) or when the plan is built, so a drop that does not
  // replay costs no route.
  const auto walk_to = [&](std::size_t to) {
    const auto& now = out.states.back();
    const std::size_t from = now[D::r]->id;
    if (from == to) return true;
    const bool holding = now[D::h].has_value();
    const std::size_t grasp = holding ? now[D::g]->id : 0;
    auto& routes = geo.records().routes;
    routes.push_back(Route{from, to, holding, grasp, true, {}, {}, 0.0});
    const Value route = Value::route(routes.size() - 1);
    return holding ? take({move_holding_template, {Value::stance(from), Value::stance(to), *now[D::h], *now[D::g], route}})
                   : take({move_template, {Value::stance(from), Value::stance(to), route}});
  };
  for (std::size_t i = 0; i < kept.size();) {
    std::size_t j = i;
    while (j < kept.size() && is_walk(kept[j].template_id)) ++j;
    if (j < kept.size() && !make_fit(kept[j])) return std::nullopt;
    if (j == i) {  // no walk before it: one where a motion drawn again stands elsewhere
      if (!walk_to(stance_of(kept[i])) || !take(kept[i])) return std::nullopt;
      ++i;
      continue;
    }
    // A run of walks: kept as it is when it starts where the robot stands and ends where the next
    // action stands, holding what the hand holds; else one walk.
    const auto& now = out.states.back();
    const std::size_t from = now[D::r]->id;
    const std::size_t to = j < kept.size() ? stance_of(kept[j]) : kept[j - 1].args[1].id;
    bool chained = kept[i].args[0].id == from && kept[j - 1].args[1].id == to;
    for (std::size_t k = i + 1; k < j; ++k) chained = chained && kept[k].args[0].id == kept[k - 1].args[1].id;
    for (std::size_t k = i; k < j; ++k)  // holding what the hand holds, with its grasp
      chained = chained && (kept[k].template_id == move_holding_template
                                ? now[D::h] == kept[k].args[2] && now[D::g] == kept[k].args[3]
                                : !now[D::h]);
    if (chained) {
      for (std::size_t k = i; k < j; ++k)
        if (!take(kept[k])) return std::nullopt;
      i = j;
      continue;
    }
    i = j;
    if (!walk_to(to)) return std::nullopt;
  }
  if (!problem.goal_holds(s)) return std::nullopt;
  // The deferred walks of a plan that replays, planned in the world of their state where a field
  // is on: where the dropped presses had left one on in the way, the walk has no path and the drop
  // is refused here (the plan built from it would fail, and with it every other drop). With every
  // field off the world is the same in any state, and the walk waits for the plan to be built.
  for (std::size_t k = 0; k < out.steps.size(); ++k) {
    if (!is_walk(out.steps[k].template_id)) continue;
    const std::size_t id = out.steps[k].args[out.steps[k].template_id == move_holding_template ? 4 : 2].id;
    Route& r = geo.records().routes[id];  // a deque: stays valid while the planner appends
    if (!r.deferred) continue;
    const std::vector<bool> fields_on = domain.fields_on(out.states[k]);
    if (std::none_of(fields_on.begin(), fields_on.end(), [](bool on) { return on; })) continue;
    auto planned = geo.plan_route_now(r.from, r.to, r.holding, r.grasp, fields_on, rng, stop);
    if (!planned) return std::nullopt;
    // The fields it crosses (off in this state) become its conditions, as for a sampled route:
    // a later replay reuses the walk only where they are off.
    r.fields_crossed = geo.fields_crossed(*planned, r.holding, r.grasp);
    r.waypoints = std::move(*planned);
    r.deferred = false;
  }
  return out;
}

}  // namespace detail_shorten

/// Action elimination: drops from `plan`, one at a time while the rest still replays to the goal
/// (detail_shorten::without), a Pick of an object with the Place that follows it (the walks
/// holding it between them), a press together with the next press of its button, or a press
/// alone. Earliest first; each accepted drop starts the scan again from there. Returns the number
/// of steps removed.
template <class Geometry>
std::size_t drop_needless_actions(Geometry& geo, const HumanoidDomain<Geometry>& domain, TaskPlan& plan, int resamples,
                                  Rng& rng, const StopCondition& stop) {
  const std::size_t before = plan.steps.size();
  const auto& steps = plan.steps;
  // The drop sets that start at step i, the larger first.
  const auto candidates = [&](std::size_t i) {
    std::vector<std::vector<std::size_t>> out;
    const auto t = steps[i].template_id;
    if (t == pick_template) {
      for (std::size_t k = i + 1; k < steps.size(); ++k) {
        if (steps[k].template_id == move_holding_template) continue;
        if (steps[k].template_id == place_template && steps[k].args[1] == steps[i].args[1]) {
          std::vector<std::size_t> set;
          for (std::size_t x = i; x <= k; ++x) set.push_back(x);
          out.push_back(std::move(set));
        }
        break;
      }
    } else if (t == press_down_template || t == press_release_template) {
      for (std::size_t k = i + 1; k < steps.size(); ++k) {
        const auto u = steps[k].template_id;
        if ((u == press_down_template || u == press_release_template) && steps[k].args[1] == steps[i].args[1]) {
          out.push_back({i, k});
          break;
        }
      }
      out.push_back({i});
    }
    return out;
  };
  // Whether the goal still holds at the end without the steps of `drop` (their effects only):
  // a drop that undoes what the goal asks for needs no walks planned or motions drawn to reject.
  // One problem for every replay: its cache keeps each test's answer (a pure function of the
  // motion and the pose) across the candidates.
  task::Problem<HumanoidDomain<Geometry>> problem(domain);
  std::set<std::vector<std::size_t>> drawn;
  const auto goal_kept = [&](const std::vector<char>& drop) {
    task::State s = problem.initial_state();
    for (std::size_t i = 0; i < plan.steps.size(); ++i)
      if (!drop[i]) s = task::apply(problem.instantiate(plan.steps[i]), std::move(s));
    return problem.goal_holds(s);
  };
  // Passes until one drops nothing: a drop can make an earlier step needless.
  for (bool again = true; again && !stop.should_stop();) {
    again = false;
    for (std::size_t i = 0; i < plan.steps.size() && !stop.should_stop();) {
      bool dropped = false;
      for (const auto& set : candidates(i)) {
        std::vector<char> drop(plan.steps.size(), 0);
        for (const std::size_t x : set) drop[x] = 1;
        if (!goal_kept(drop)) continue;
        if (auto shorter = detail_shorten::without(geo, domain, problem, plan, drop, resamples, drawn, rng, stop)) {
          plan = std::move(*shorter);
          dropped = again = true;
          break;
        }
      }
      if (!dropped) ++i;
    }
  }
  return before - plan.steps.size();
}

}  // namespace htamp::humanoid
