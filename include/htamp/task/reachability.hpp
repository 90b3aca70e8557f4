#pragma once
// HBF's two reachability computations (Garrett et al. 2015, Sec. IV):
//  - the backward reachability graph: conditions and the sampled action instances that achieve them,
//    grown from the goal; one graph shared by every search state, so an action sampled once (a pick
//    with its standing trajectories, say) is reconsidered from every later state;
//  - forward relaxed reachability from a state over the graph's actions (delete relaxation), giving
//    h_add / h_max, the relaxed plan and h_FF, and which conditions are still unreached.

#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>
#include <vector>

#include "htamp/core/stop.hpp"
#include "htamp/task/action.hpp"
#include "htamp/task/domain.hpp"
#include "htamp/task/problem.hpp"

namespace htamp::task {

using ActionId = std::uint32_t;
using CondId = std::uint32_t;
using SamplerId = std::uint32_t;
inline constexpr std::uint32_t no_id = std::numeric_limits<std::uint32_t>::max();
inline constexpr double infinity = std::numeric_limits<double>::infinity();

enum class HeuristicKind { FF, Add, Max };

/// Statistics of the samplers that share a name (the sampler's `name()`, or "achieve <variable>").
struct SamplerStats {
  std::size_t calls = 0, produced = 0, new_actions = 0, failures = 0, exhausted = 0;
  double seconds = 0;
};
/// Statistics of the action instances sampled for one template.
struct TemplateStats {
  std::string name;
  std::size_t produced = 0, new_actions = 0;
  /// Successors proposed through an action of this template that was sampled while an earlier
  /// state was evaluated: a sampled action reused from another state (the paper's section III).
  std::size_t reused = 0;
};

/// The backward reachability graph. Conditions are interned; each keeps its consumers (the actions
/// that need it) and its samplers: one, or one per value of the variable it is conditioned on.
template <domain D>
class ReachabilityGraph {
 public:
  using Value = typename D::Value;
  static constexpr ValueId unconditioned = std::numeric_limits<ValueId>::max();

  explicit ReachabilityGraph(Problem<D>& p) : problem_(&p) {
    for (const auto& t : p.templates()) template_stats_.push_back({t.name, 0, 0});
    for (const auto& g : p.goal()) {
      goal_.push_back(intern_condition(g));
      depth_[goal_.back()] = 0;
    }
  }

  const std::vector<Condition>& conditions() const noexcept { return conds_; }
  const std::vector<ActionInstance>& actions() const noexcept { return actions_; }
  const std::vector<CondId>& goal() const noexcept { return goal_; }
  const std::vector<CondId>& action_conditions(ActionId a) const { return action_cons_[a]; }
  const std::vector<ActionId>& consumers(CondId c) const { return consumers_[c]; }
  /// Backward distance from the goal: 0 for goal conditions, d + 1 for the conditions of an action
  /// sampled for a condition at distance d (as far as seen so far).
  std::uint32_t depth(CondId c) const { return depth_[c]; }
  const std::vector<CondId>& tests_on(VarId x) const {
    static const std::vector<CondId> empty;
    const auto it = tests_on_var_.find(x);
    return it == tests_on_var_.end() ? empty : it->second;
  }
  /// The equality condition `x == v`, if it is in the graph.
  CondId find_equality(VarId x, ValueId v) const {
    const auto it = eq_index_.find(key(x, v));
    return it == eq_index_.end() ? no_id : it->second;
  }
  std::size_t sampler_count() const noexcept { return samplers_.size(); }
  const std::map<std::string, SamplerStats>& sampler_stats() const noexcept { return sampler_stats_; }
  const std::vector<TemplateStats>& template_stats() const noexcept { return template_stats_; }
  std::size_t duplicate_samples() const noexcept { return duplicates_; }

  CondId intern_condition(const Condition& c) {
    auto [it, inserted] = cond_index_.emplace(c, static_cast<CondId>(conds_.size()));
    if (!inserted) return it->second;
    const CondId id = it->second;
    conds_.push_back(c);
    consumers_.emplace_back();
    depth_.push_back(no_id);
    conditioned_on_.push_back(problem_->domain().conditioned_on(problem_->spec(c)));
    if (c.is_test()) tests_on_var_[c.var].push_back(id);
    else eq_index_.emplace(key(c.var, c.value), id);
    return id;
  }

  /// Adds an instance unless an equal one (same template and arguments) is there; new instances bring
  /// their conditions into the graph, which become active in turn.
  /// `depth`: the depth of the condition it was sampled for (its conditions get depth + 1).
  std::pair<ActionId, bool> add_action(ActionInstance a, std::uint32_t depth = no_id - 1) {
    auto [it, inserted] =
        action_index_.emplace(std::make_pair(a.template_id, a.args), static_cast<ActionId>(actions_.size()));
    const ActionId id = it->second;
    if (!inserted) {
      for (CondId c : action_cons_[id]) depth_[c] = std::min(depth_[c], depth + 1);
      return {id, false};
    }
    std::vector<CondId> cons;
    for (const auto& c : a.con) cons.push_back(intern_condition(c));
    for (CondId c : cons) {
      consumers_[c].push_back(id);
      depth_[c] = std::min(depth_[c], depth + 1);
    }
    action_cons_.push_back(std::move(cons));
    actions_.push_back(std::move(a));
    return {id, true};
  }

  /// The sampler of condition c for state s, created on first use: the only one of c, or, when the
  /// domain conditions c on a variable x (requirement 6), the one for s's value of x.
  SamplerId sampler_for(CondId c, const State& s) {
    const std::optional<VarId> x = conditioned_on_[c];
    const ValueId given = x ? s[*x] : unconditioned;
    auto [it, inserted] = sampler_index_.emplace(std::make_pair(c, given), static_cast<SamplerId>(samplers_.size()));
    if (!inserted) return it->second;
    const ConditionSpec<Value> spec = problem_->spec(conds_[c]);
    auto sampler = problem_->domain().make_sampler(spec, x ? &problem_->value(given) : nullptr);
    std::string label;
    if constexpr (requires { { sampler.name() } -> std::convertible_to<std::string>; }) label = sampler.name();
    else label = "achieve " + problem_->variables()[conds_[c].var];
    samplers_.push_back({c, std::move(sampler), false, 0, std::move(label)});
    return it->second;
  }
  /// Whether the sampler of c for s exists and is exhausted.
  bool exhausted_for(CondId c, const State& s) const {
    const std::optional<VarId> x = conditioned_on_[c];
    const auto it = sampler_index_.find(std::make_pair(c, x ? s[*x] : unconditioned));
    return it != sampler_index_.end() && samplers_[it->second].exhausted;
  }
  bool exhausted(SamplerId id) const { return samplers_[id].exhausted; }
  std::size_t calls(SamplerId id) const { return samplers_[id].calls; }

  /// Whether some condition's sampler for s could still produce (not created yet, or not exhausted).
  bool can_produce(const State& s) const {
    for (CondId c = 0; c < conds_.size(); ++c)
      if (!exhausted_for(c, s)) return true;
    return false;
  }

  /// One resumable sampler call within `budget`. Returns true when a new action entered the graph.
  bool call_sampler(SamplerId id, Rng& rng, const StopCondition& budget) {
    auto& rec = samplers_[id];
    if (rec.exhausted) return false;
    SampleContext ctx{rng, budget};
    const auto t0 = Clock::now();
    SampleResult<Value> res = rec.sampler.next(ctx);
    SamplerStats& st = sampler_stats_[rec.label];
    st.seconds += seconds_since(t0);
    ++st.calls;
    ++rec.calls;
    switch (res.status) {
      case SampleStatus::Exhausted:
        rec.exhausted = true;
        ++st.exhausted;
        return false;
      case SampleStatus::Failed:
        ++st.failures;
        return false;
      case SampleStatus::Produced:
        break;
    }
    ++st.produced;
    ActionInstance a = problem_->instantiate(res.action);
    const Condition& c = conds_[rec.cond];
    const auto v = assigned_value(a, c.var);
    auto oracle = problem_->oracle();
    HTAMP_CHECK(v && holds_for_value(c, *v, oracle),
                "sampler '" + rec.label + "' produced a " + problem_->templates()[a.template_id].name +
                    " that does not achieve its condition (domain requirement 7)");
    TemplateStats& ts = template_stats_[a.template_id];
    ++ts.produced;
    const bool added = add_action(std::move(a), depth_[rec.cond]).second;
    if (added) {
      ++st.new_actions;
      ++ts.new_actions;
    } else {
      ++duplicates_;
    }
    return added;
  }

 private:
  struct SamplerRecord {
    CondId cond;
    typename D::Sampler sampler;
    bool exhausted;
    std::size_t calls;
    std::string label;
  };
  static std::uint64_t key(VarId x, ValueId v) { return (static_cast<std::uint64_t>(x) << 32) | v; }

  Problem<D>* problem_;
  std::vector<Condition> conds_;
  std::map<Condition, CondId> cond_index_;
  std::vector<std::optional<VarId>> conditioned_on_;
  std::vector<std::vector<ActionId>> consumers_;
  std::vector<std::uint32_t> depth_;
  std::unordered_map<std::uint64_t, CondId> eq_index_;       // lookups only
  std::map<VarId, std::vector<CondId>> tests_on_var_;
  std::vector<ActionInstance> actions_;
  std::vector<std::vector<CondId>> action_cons_;
  std::map<std::pair<TemplateId, std::vector<ValueId>>, ActionId> action_index_;
  std::deque<SamplerRecord> samplers_;
  std::map<std::pair<CondId, ValueId>, SamplerId> sampler_index_;
  std::vector<CondId> goal_;
  std::map<std::string, SamplerStats> sampler_stats_;
  std::vector<TemplateStats> template_stats_;
  std::size_t duplicates_ = 0;
};

/// Forward relaxed reachability from one state.
struct RelaxedResult {
  bool goal_reachable = false;
  double goal_cost = infinity;  ///< h_add (FF, Add) or h_max (Max) of the goal
  double h_ff = infinity;       ///< cost of the relaxed plan
  std::vector<ActionId> relaxed_plan;  ///< in the order the actions became reachable
  std::vector<char> cond_reached;      ///< per condition: reachable under the delete relaxation
  std::vector<char> cond_satisfied;    ///< per condition: true in the state itself
  std::vector<ActionId> applicable;    ///< graph actions applicable in the state, by id
  bool interrupted = false;            ///< the stop condition ended the pass: nothing above is final

  double value(HeuristicKind k) const { return k == HeuristicKind::FF ? h_ff : goal_cost; }
};

/// Relaxed forward reachability over the graph's actions from s (a generalized Dijkstra over facts
/// `var = value`): a condition is reached by the cheapest reached fact that satisfies it (a test
/// condition: any reached value of its variable that passes the test), an action when all its
/// conditions are. Costs combine by sum (h_add; FF uses h_add best supporters) or max (h_max).
/// The relaxed plan is extracted backward from the goal through best supporters.
/// `stop` (optional) is polled every 256 steps: on a big graph one pass is long (seconds under the
/// sanitizers), and a time limit or cancel must end it; the result is then `interrupted`.
template <domain D>
RelaxedResult relaxed_reachability(const ReachabilityGraph<D>& g, Problem<D>& p, const State& s, HeuristicKind kind,
                                   const StopCondition* stop = nullptr) {
  const auto& conds = g.conditions();
  const auto& actions = g.actions();
  const std::size_t nc = conds.size(), na = actions.size();
  auto oracle = p.oracle();
  RelaxedResult r;
  r.cond_reached.assign(nc, 0);
  r.cond_satisfied.assign(nc, 0);
  const auto stopped = [&](std::size_t step) {
    if ((step & 255u) != 255u || !stop || !stop->should_stop()) return false;
    r.interrupted = true;
    return true;
  };
  for (CondId c = 0; c < nc; ++c) {
    r.cond_satisfied[c] = holds(conds[c], s, oracle);  // the lazy geometric tests run here
    if (stopped(c)) return r;
  }
  for (ActionId a = 0; a < na; ++a) {
    bool ok = true;
    for (CondId c : g.action_conditions(a)) ok = ok && r.cond_satisfied[c];
    if (ok) r.applicable.push_back(a);
  }

  std::vector<double> cond_cost(nc, infinity);
  std::vector<std::uint32_t> cond_support(nc, no_id);  // the fact that reached it
  std::vector<std::uint32_t> remaining(na);
  std::vector<double> acc(na, 0.0);
  std::vector<std::uint32_t> reach_order(na, no_id);
  std::uint32_t reached_actions = 0;
  for (ActionId a = 0; a < na; ++a) remaining[a] = static_cast<std::uint32_t>(g.action_conditions(a).size());

  struct Fact {
    VarId var;
    ValueId value;
    double cost;
    ActionId support;
    bool settled;
  };
  std::vector<Fact> facts;
  std::unordered_map<std::uint64_t, std::uint32_t> fact_index;  // lookups only
  using Entry = std::tuple<double, std::uint64_t, std::uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  std::uint64_t seq = 0;
  auto push_fact = [&](VarId x, ValueId v, double cost, ActionId support) {
    const std::uint64_t k = (static_cast<std::uint64_t>(x) << 32) | v;
    auto [it, inserted] = fact_index.emplace(k, static_cast<std::uint32_t>(facts.size()));
    if (inserted) facts.push_back({x, v, infinity, no_id, false});
    Fact& f = facts[it->second];
    if (f.settled || cost >= f.cost) return;
    f.cost = cost;
    f.support = support;
    heap.emplace(cost, seq++, it->second);
  };
  auto reach_action = [&](ActionId a, double base) {
    reach_order[a] = reached_actions++;
    const double cost = base + actions[a].cost;
    for (const auto& e : actions[a].eff) push_fact(e.var, e.value, cost, a);
  };
  std::vector<char> is_goal(nc, 0);
  std::size_t goal_left = 0;
  for (CondId c : g.goal())
    if (!is_goal[c]) is_goal[c] = 1, ++goal_left;
  auto reach_cond = [&](CondId c, double cost, std::uint32_t fact) {
    r.cond_reached[c] = 1;
    cond_cost[c] = cost;
    cond_support[c] = fact;
    if (is_goal[c]) --goal_left;
    for (ActionId a : g.consumers(c)) {
      acc[a] = kind == HeuristicKind::Max ? std::max(acc[a], cost) : acc[a] + cost;
      if (--remaining[a] == 0) reach_action(a, acc[a]);
    }
  };

  for (VarId x = 0; x < s.size(); ++x) push_fact(x, s[x], 0.0, no_id);
  for (ActionId a = 0; a < na; ++a)
    if (remaining[a] == 0) reach_action(a, 0.0);
  for (std::size_t step = 0; !heap.empty() && goal_left > 0; ++step) {
    if (stopped(step)) return r;
    const auto [cost, unused, fi] = heap.top();
    (void)unused;
    heap.pop();
    if (facts[fi].settled || cost > facts[fi].cost) continue;
    facts[fi].settled = true;
    const VarId x = facts[fi].var;
    const ValueId v = facts[fi].value;
    if (const CondId c = g.find_equality(x, v); c != no_id && !r.cond_reached[c]) reach_cond(c, cost, fi);
    for (CondId c : g.tests_on(x))
      if (!r.cond_reached[c] && p.test(conds[c].test, v)) reach_cond(c, cost, fi);
  }

  r.goal_reachable = goal_left == 0;
  if (!r.goal_reachable) return r;
  r.goal_cost = 0;
  for (CondId c : g.goal())
    r.goal_cost = kind == HeuristicKind::Max ? std::max(r.goal_cost, cond_cost[c]) : r.goal_cost + cond_cost[c];

  // Relaxed plan: best supporters, backward from the goal.
  std::vector<char> marked(na, 0);
  std::vector<CondId> stack(g.goal().begin(), g.goal().end());
  while (!stack.empty()) {
    const CondId c = stack.back();
    stack.pop_back();
    const ActionId a = facts[cond_support[c]].support;
    if (a == no_id || marked[a]) continue;
    marked[a] = 1;
    r.relaxed_plan.push_back(a);
    for (CondId d : g.action_conditions(a)) stack.push_back(d);
  }
  std::sort(r.relaxed_plan.begin(), r.relaxed_plan.end(),
            [&](ActionId a, ActionId b) { return reach_order[a] < reach_order[b]; });
  r.h_ff = 0;
  for (ActionId a : r.relaxed_plan) r.h_ff += actions[a].cost;
  return r;
}

}  // namespace htamp::task
