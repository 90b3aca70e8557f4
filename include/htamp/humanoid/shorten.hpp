#pragma once
// Post-search plan shortening: loops that differ only in where the robot stands.
//
// The search drops a loop that comes back to the very same state (task::loop_free). It keeps one
// that comes back to the same world, hand and grasp with the robot at another stance: a block put
// down and picked up again with the same grasp, a button pressed and released with only walking
// between. Such a stretch of the plan did nothing but move the robot, so one walk from where it
// began to where it ended replaces it, planned now in the world of that state (the same fields on,
// the same held object and grasp). Every step after it starts from the same state as before, so
// the rest of the plan stays applicable and reaches the same goal; the planner re-validates the
// shortened plan before it returns it.

#include <cstddef>
#include <optional>
#include <vector>

#include "htamp/core/random.hpp"
#include "htamp/core/stop.hpp"
#include "htamp/humanoid/domain.hpp"
#include "htamp/task/action.hpp"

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
        auto& routes = geo.records().routes;
        routes.push_back(Route{from, to, holding, grasp, false, std::move(*waypoints), {}, seconds_since(t0)});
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

}  // namespace htamp::humanoid
