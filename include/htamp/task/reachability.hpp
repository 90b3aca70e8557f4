#pragma once
// HBF's two reachability computations (Garrett et al. 2015, Sec. IV):
//  - the backward reachability graph: conditions and the sampled action instances that achieve them,
//    grown from the goal; one graph shared by every search state, so an action sampled once (a pick
//    with its standing trajectories, say) is reconsidered from every later state;
//  - forward relaxed reachability from a state over the graph's actions (delete relaxation), giving
//    h_add / h_max, the relaxed plan and h_FF, and which conditions are still unreached;
//  - the red-black value of that relaxed plan (red_black_value): the plan replayed with the
//    domain's black variables (the hand, buttons, force fields) keeping one value at a time.

#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <map>
#include <optional>
#include <queue>
#include <span>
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

/// FF: the relaxed plan's cost (Hoffmann and Nebel 2001); Add, Max: h_add, h_max of the goal;
/// RedBlack: the relaxed plan repaired for the domain's black variables (red_black_value).
enum class HeuristicKind { FF, Add, Max, RedBlack };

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
    return x < tests_on_var_.size() ? tests_on_var_[x] : empty;
  }
  /// The equality condition `x == v`, if it is in the graph.
  CondId find_equality(VarId x, ValueId v) const {
    const auto it = eq_index_.find(key(x, v));
    return it == eq_index_.end() ? no_id : it->second;
  }
  /// The relaxation's flat view (relaxed_reachability), kept as the graph grows: the facts
  /// `var = value` that an action assigns or an equality condition names, numbered, each with its
  /// equality condition; each action's conditions, effect facts and cost in flat arrays. A pass
  /// over ten thousand actions then reads contiguous memory and hashes only the state's values.
  struct Fact {
    VarId var;
    ValueId value;
    CondId equality;  ///< the condition `var == value`, or no_id
  };
  const std::vector<Fact>& facts() const noexcept { return facts_; }
  /// The fact `x = v`, or no_id when no action assigns it and no condition names it.
  std::uint32_t find_fact(VarId x, ValueId v) const {
    const auto it = fact_index_.find(key(x, v));
    return it == fact_index_.end() ? no_id : it->second;
  }
  std::span<const CondId> flat_conditions(ActionId a) const {
    return {con_flat_.data() + con_begin_[a], con_begin_[a + 1] - con_begin_[a]};
  }
  std::span<const std::uint32_t> effect_facts(ActionId a) const {
    return {eff_flat_.data() + eff_begin_[a], eff_begin_[a + 1] - eff_begin_[a]};
  }
  double cost(ActionId a) const { return cost_[a]; }
  /// The actions whose first effect is fact f, by id (red_black_value's substitutes).
  const std::vector<ActionId>& first_effect_of(std::uint32_t f) const { return by_first_effect_[f]; }
  /// The actions that assign a black variable (Problem::black_variables()), by id: the only ones
  /// a red-black repair takes.
  const std::vector<ActionId>& black_changers() const noexcept { return black_changers_; }

  /// Refinement (domain requirement 11): whether action a was refined, whether that changed it,
  /// and whether it turned out infeasible. A dead action is applicable in no state and reached in
  /// no relaxation.
  bool refined(ActionId a) const { return a < refined_.size() && refined_[a] != 0; }
  bool changed(ActionId a) const { return a < refined_.size() && refined_[a] == 1 + static_cast<char>(Refinement::Refined); }
  bool dead(ActionId a) const { return a < refined_.size() && refined_[a] == 1 + static_cast<char>(Refinement::Infeasible); }
  void set_refined(ActionId a, Refinement r) {
    if (refined_.size() <= a) refined_.resize(actions_.size(), 0);
    refined_[a] = static_cast<char>(1 + static_cast<char>(r));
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
    if (c.is_test()) {
      if (tests_on_var_.size() <= c.var) tests_on_var_.resize(c.var + 1);
      tests_on_var_[c.var].push_back(id);
    } else {
      eq_index_.emplace(key(c.var, c.value), id);
      facts_[intern_fact(c.var, c.value)].equality = id;
    }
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
    con_flat_.insert(con_flat_.end(), cons.begin(), cons.end());
    con_begin_.push_back(static_cast<std::uint32_t>(con_flat_.size()));
    bool changes_black = false;
    for (const Assignment& e : a.eff) {
      eff_flat_.push_back(intern_fact(e.var, e.value));
      changes_black = changes_black || problem_->black_variables()[e.var];
    }
    if (!a.eff.empty()) by_first_effect_[eff_flat_[eff_begin_.back()]].push_back(id);
    if (changes_black) black_changers_.push_back(id);
    eff_begin_.push_back(static_cast<std::uint32_t>(eff_flat_.size()));
    cost_.push_back(a.cost);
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
  std::uint32_t intern_fact(VarId x, ValueId v) {
    auto [it, inserted] = fact_index_.emplace(key(x, v), static_cast<std::uint32_t>(facts_.size()));
    if (inserted) facts_.push_back({x, v, find_equality(x, v)}), by_first_effect_.emplace_back();
    return it->second;
  }

  Problem<D>* problem_;
  std::vector<Condition> conds_;
  std::map<Condition, CondId> cond_index_;
  std::vector<std::optional<VarId>> conditioned_on_;
  std::vector<std::vector<ActionId>> consumers_;
  std::vector<std::uint32_t> depth_;
  std::unordered_map<std::uint64_t, CondId> eq_index_;       // lookups only
  std::vector<std::vector<CondId>> tests_on_var_;  // by variable
  std::vector<Fact> facts_;
  std::unordered_map<std::uint64_t, std::uint32_t> fact_index_;  // lookups only
  std::vector<CondId> con_flat_;
  std::vector<std::uint32_t> con_begin_{0}, eff_begin_{0}, eff_flat_;
  std::vector<double> cost_;
  std::vector<std::vector<ActionId>> by_first_effect_;  // by fact
  std::vector<ActionId> black_changers_;
  std::vector<ActionInstance> actions_;
  std::vector<char> refined_;  // per action: 0 not refined, else 1 + its Refinement (requirement 11)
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
  double h_rb = infinity;       ///< red_black_value of the relaxed plan (RedBlack only)
  std::vector<double> cond_cost;       ///< per condition: its h_add (h_max) from the state
  std::vector<ActionId> relaxed_plan;  ///< in the order the actions became reachable
  std::vector<char> cond_reached;      ///< per condition: reachable under the delete relaxation
  std::vector<char> cond_satisfied;    ///< per condition: true in the state itself
  std::vector<ActionId> applicable;    ///< graph actions applicable in the state, by id
  bool interrupted = false;            ///< the stop condition ended the pass: nothing above is final

  double value(HeuristicKind k) const {
    switch (k) {
      case HeuristicKind::FF: return h_ff;
      case HeuristicKind::RedBlack: return h_rb;
      case HeuristicKind::Add:
      case HeuristicKind::Max: break;
    }
    return goal_cost;
  }
};

/// The red-black value of a relaxed plan (after Katz, Hoffmann and Domshlak, "Red-black relaxed
/// plan heuristics", AAAI 2013; and Domshlak, Hoffmann, Katz, AIJ 2015). The domain's black
/// variables (Problem::black_variables(): the hand, buttons, force fields) keep one value at a
/// time; the others (red) keep every value they had, as in the delete relaxation. The relaxed plan
/// is replayed in its order under these semantics; where an action's black conditions do not hold,
/// the cheapest repair is inserted first: a sequence of graph actions that change black variables
/// (place the block to free the hand, press the button back), found by Dijkstra over the black
/// variables' values. A repair step's red conditions that do not hold yet are paid at their h_add
/// from s and granted. So a plan that needs the hand twice, or a field both on and off, costs what
/// the detour costs, where h_FF sees it for free. Without black variables this is h_FF. A repair
/// the graph cannot make (its actions are not sampled yet) costs one step per unmet condition.
/// Before repairing, an action with the same effects whose conditions already hold is taken
/// instead. Called by the search once per evaluation (RelaxedResult::h_rb), not per relaxation.
template <domain D>
double red_black_value(const ReachabilityGraph<D>& g, Problem<D>& p, const State& s, const RelaxedResult& r) {
  if (!r.goal_reachable) return infinity;
  const std::vector<char>& black = p.black_variables();
  const auto& conds = g.conditions();
  const auto& actions = g.actions();
  auto oracle = p.oracle();
  std::vector<VarId> black_vars;
  std::vector<std::size_t> slot(s.size(), 0);  // a black variable's index in black_vars (and in a Key)
  for (VarId x = 0; x < s.size(); ++x)
    if (black[x]) slot[x] = black_vars.size(), black_vars.push_back(x);
  if (black_vars.empty()) return r.h_ff;

  // The red-black state: black variables' current values, red variables' values so far, and the
  // red conditions a repair granted.
  std::vector<ValueId> current(s.values().begin(), s.values().end());
  std::vector<std::vector<ValueId>> red(s.size());
  for (VarId x = 0; x < s.size(); ++x)
    if (!black[x]) red[x].push_back(s[x]);
  std::vector<char> granted(conds.size(), 0);
  auto red_holds = [&](CondId c) {
    if (granted[c]) return true;
    for (ValueId v : red[conds[c].var])
      if (holds_for_value(conds[c], v, oracle)) return true;
    return false;
  };
  auto apply_rb = [&](ActionId a) {
    for (const auto& e : actions[a].eff) {
      if (black[e.var]) current[e.var] = e.value;
      else if (std::find(red[e.var].begin(), red[e.var].end(), e.value) == red[e.var].end())
        red[e.var].push_back(e.value);
    }
  };
  // The actions that change a black variable: the only ones a repair needs.
  const std::vector<ActionId>& changers = g.black_changers();

  // Dijkstra over black assignments (the black variables' values, in black_vars order) from
  // `current` to one where every condition of `need` holds. Returns the repair's cost, or infinity.
  using Key = std::vector<ValueId>;
  auto repair = [&](const std::vector<CondId>& need) -> double {
    auto key_of = [&](const std::vector<ValueId>& full) {
      Key k;
      k.reserve(black_vars.size());
      for (VarId x : black_vars) k.push_back(full[x]);
      return k;
    };
    auto black_value = [&](const Key& k, VarId x) { return k[slot[x]]; };
    auto satisfied = [&](const Key& k) {
      for (CondId c : need)
        if (!holds_for_value(conds[c], black_value(k, conds[c].var), oracle)) return false;
      return true;
    };
    struct Node {
      Key key;
      double cost;
      std::uint32_t parent;
      ActionId via;
      bool closed = false;
    };
    std::vector<Node> nodes{{key_of(current), 0.0, no_id, no_id}};
    std::map<Key, std::uint32_t> index{{nodes[0].key, 0}};
    using Entry = std::pair<double, std::uint32_t>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
    heap.emplace(0.0, 0);
    constexpr std::size_t max_nodes = 512;  // black state spaces here are tens of assignments
    while (!heap.empty()) {
      const auto [cost, n] = heap.top();
      heap.pop();
      if (nodes[n].closed) continue;
      nodes[n].closed = true;
      if (satisfied(nodes[n].key)) {
        // Replay the path: black effects, red effects, granted red conditions.
        std::vector<std::uint32_t> path;
        for (std::uint32_t m = n; nodes[m].parent != no_id; m = nodes[m].parent) path.push_back(m);
        for (auto it = path.rbegin(); it != path.rend(); ++it) {
          const ActionId a = nodes[*it].via;
          for (CondId c : g.action_conditions(a))
            if (!black[conds[c].var]) granted[c] = 1;
          apply_rb(a);
        }
        return nodes[n].cost;
      }
      if (nodes.size() >= max_nodes) continue;
      const Key here = nodes[n].key;
      for (ActionId a : changers) {
        if (g.dead(a)) continue;
        double extra = 0;
        bool ok = true;
        for (CondId c : g.action_conditions(a)) {
          const Condition& cd = conds[c];
          if (black[cd.var]) {
            ok = holds_for_value(cd, black_value(here, cd.var), oracle);
          } else if (!red_holds(c)) {
            ok = r.cond_reached[c] != 0;
            extra += r.cond_cost[c];
          }
          if (!ok) break;
        }
        if (!ok) continue;
        Key next = here;
        for (const auto& e : actions[a].eff)
          if (black[e.var])
            next[slot[e.var]] = e.value;
        const double c2 = cost + actions[a].cost + extra;
        auto [it, inserted] = index.emplace(next, static_cast<std::uint32_t>(nodes.size()));
        if (inserted) {
          nodes.push_back({std::move(next), c2, n, a});
        } else if (c2 < nodes[it->second].cost && !nodes[it->second].closed) {
          nodes[it->second].cost = c2;
          nodes[it->second].parent = n;
          nodes[it->second].via = a;
        } else {
          continue;
        }
        heap.emplace(c2, it->second);
      }
    }
    return infinity;
  };

  double h = 0;
  std::vector<CondId> need;
  // When a black condition of cs fails, `need` is all of cs's black conditions: the repair must
  // leave the ones that hold holding (the hand on the block while the switch is thrown back).
  auto unmet_black = [&](const std::vector<CondId>& cs) {
    need.clear();
    bool unmet = false;
    for (CondId c : cs)
      if (black[conds[c].var]) {
        need.push_back(c);
        unmet = unmet || !holds_for_value(conds[c], current[conds[c].var], oracle);
      }
    if (!unmet) need.clear();
    return unmet;
  };
  auto settle = [&](const std::vector<CondId>& cs) {
    if (!unmet_black(cs)) return;
    const double fix = repair(need);
    if (fix < infinity) {
      h += fix;
      return;
    }
    // No repair in the graph as it stands: one step per unmet condition, and the equalities set.
    h += static_cast<double>(need.size());
    for (CondId c : need)
      if (!conds[c].is_test()) current[conds[c].var] = conds[c].value;
  };
  // A substitute for relaxed-plan action a whose black conditions fail: an action with the same
  // effects whose conditions hold as things are (carry the block where the relaxed plan walked
  // with an empty hand, which h_add preferred because the hand was also empty).
  auto substitute = [&](ActionId a) -> ActionId {
    if (actions[a].eff.empty()) return no_id;
    ActionId best = no_id;
    for (ActionId b : g.first_effect_of(g.effect_facts(a)[0])) {
      if (b == a || g.dead(b) || actions[b].eff != actions[a].eff ||
          (best != no_id && actions[b].cost >= actions[best].cost))
        continue;
      bool ok = true;
      for (CondId c : g.action_conditions(b)) {
        const Condition& cd = conds[c];
        ok = black[cd.var] ? holds_for_value(cd, current[cd.var], oracle) : red_holds(c);
        if (!ok) break;
      }
      if (ok) best = b;
    }
    return best;
  };
  // The replay, in the relaxed plan's order (the order its actions became reachable).
  for (ActionId a : r.relaxed_plan) {
    if (unmet_black(g.action_conditions(a)))
      if (const ActionId b = substitute(a); b != no_id) a = b;
    settle(g.action_conditions(a));
    h += actions[a].cost;
    apply_rb(a);
  }
  settle(g.goal());
  return h;
}

/// Scratch space of relaxed_reachability: kept by the caller between passes, so a pass allocates
/// only its result once the vectors have their size.
struct RelaxedWorkspace {
  std::vector<double> fact_cost, acc;
  std::vector<std::uint32_t> fact_support, cond_support, remaining, reach_order, extra, state_fact;
  std::vector<char> fact_settled, is_goal, marked;
  std::vector<std::tuple<double, std::uint64_t, std::uint32_t>> heap;
  std::vector<CondId> stack;
};

/// Relaxed forward reachability over the graph's actions from s (a generalized Dijkstra over facts
/// `var = value`): a condition is reached by the cheapest reached fact that satisfies it (a test
/// condition: any reached value of its variable that passes the test), an action when all its
/// conditions are. Costs combine by sum (h_add; FF uses h_add best supporters) or max (h_max).
/// The relaxed plan is extracted backward from the goal through best supporters.
/// `stop` (optional) is polled every 256 steps: on a big graph one pass is long (seconds under the
/// sanitizers), and a time limit or cancel must end it; the result is then `interrupted`.
/// `ws` (optional): scratch kept between passes (the search keeps one).
template <domain D>
RelaxedResult relaxed_reachability(const ReachabilityGraph<D>& g, Problem<D>& p, const State& s, HeuristicKind kind,
                                   const StopCondition* stop = nullptr, RelaxedWorkspace* ws = nullptr) {
  RelaxedWorkspace local;
  RelaxedWorkspace& w = ws ? *ws : local;
  const auto& conds = g.conditions();
  const auto& graph_facts = g.facts();
  const std::size_t nc = conds.size(), na = g.actions().size(), nf = graph_facts.size();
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
    bool ok = !g.dead(a);
    for (CondId c : g.flat_conditions(a)) ok = ok && r.cond_satisfied[c];
    if (ok) r.applicable.push_back(a);
  }

  std::vector<double>& cond_cost = r.cond_cost;
  cond_cost.assign(nc, infinity);
  w.cond_support.assign(nc, no_id);  // the fact that reached it
  w.remaining.resize(na);
  w.acc.assign(na, 0.0);
  w.reach_order.assign(na, no_id);
  std::uint32_t reached_actions = 0;
  for (ActionId a = 0; a < na; ++a)  // a dead action keeps one condition more than it has: never reached
    w.remaining[a] = static_cast<std::uint32_t>(g.flat_conditions(a).size()) + (g.dead(a) ? 1 : 0);

  // Facts: the graph's, then one per state value that no action assigns and no condition names
  // (w.extra holds its variable); such a value can only pass tests.
  w.extra.clear();
  std::vector<std::uint32_t>& state_fact = w.state_fact;
  state_fact.resize(s.size());
  for (VarId x = 0; x < s.size(); ++x) {
    state_fact[x] = g.find_fact(x, s[x]);
    if (state_fact[x] == no_id) state_fact[x] = static_cast<std::uint32_t>(nf + w.extra.size()), w.extra.push_back(x);
  }
  const std::size_t nfacts = nf + w.extra.size();
  w.fact_cost.assign(nfacts, infinity);
  w.fact_support.assign(nfacts, no_id);
  w.fact_settled.assign(nfacts, 0);
  auto& heap = w.heap;
  heap.clear();
  const auto later = std::greater<>{};
  std::uint64_t seq = 0;
  auto push_fact = [&](std::uint32_t f, double cost, ActionId support) {
    if (w.fact_settled[f] || cost >= w.fact_cost[f]) return;
    w.fact_cost[f] = cost;
    w.fact_support[f] = support;
    heap.emplace_back(cost, seq++, f);
    std::push_heap(heap.begin(), heap.end(), later);
  };
  auto reach_action = [&](ActionId a, double base) {
    w.reach_order[a] = reached_actions++;
    const double cost = base + g.cost(a);
    for (std::uint32_t f : g.effect_facts(a)) push_fact(f, cost, a);
  };
  w.is_goal.assign(nc, 0);
  std::size_t goal_left = 0;
  for (CondId c : g.goal())
    if (!w.is_goal[c]) w.is_goal[c] = 1, ++goal_left;
  auto reach_cond = [&](CondId c, double cost, std::uint32_t fact) {
    r.cond_reached[c] = 1;
    cond_cost[c] = cost;
    w.cond_support[c] = fact;
    if (w.is_goal[c]) --goal_left;
    for (ActionId a : g.consumers(c)) {
      w.acc[a] = kind == HeuristicKind::Max ? std::max(w.acc[a], cost) : w.acc[a] + cost;
      if (--w.remaining[a] == 0) reach_action(a, w.acc[a]);
    }
  };

  for (VarId x = 0; x < s.size(); ++x) push_fact(state_fact[x], 0.0, no_id);
  for (ActionId a = 0; a < na; ++a)
    if (w.remaining[a] == 0) reach_action(a, 0.0);
  for (std::size_t step = 0; !heap.empty() && goal_left > 0; ++step) {
    if (stopped(step)) return r;
    std::pop_heap(heap.begin(), heap.end(), later);
    const auto [cost, unused, fi] = heap.back();
    (void)unused;
    heap.pop_back();
    if (w.fact_settled[fi] || cost > w.fact_cost[fi]) continue;
    w.fact_settled[fi] = 1;
    const bool extra = fi >= nf;
    const VarId x = extra ? w.extra[fi - nf] : graph_facts[fi].var;
    const ValueId v = extra ? s[x] : graph_facts[fi].value;
    if (const CondId c = extra ? no_id : graph_facts[fi].equality; c != no_id && !r.cond_reached[c])
      reach_cond(c, cost, fi);
    for (CondId c : g.tests_on(x))
      if (!r.cond_reached[c] && p.test(conds[c].test, v)) reach_cond(c, cost, fi);
  }

  r.goal_reachable = goal_left == 0;
  if (!r.goal_reachable) return r;
  r.goal_cost = 0;
  for (CondId c : g.goal())
    r.goal_cost = kind == HeuristicKind::Max ? std::max(r.goal_cost, cond_cost[c]) : r.goal_cost + cond_cost[c];

  // Relaxed plan: best supporters, backward from the goal.
  w.marked.assign(na, 0);
  auto& stack = w.stack;
  stack.assign(g.goal().begin(), g.goal().end());
  while (!stack.empty()) {
    const CondId c = stack.back();
    stack.pop_back();
    const ActionId a = w.fact_support[w.cond_support[c]];
    if (a == no_id || w.marked[a]) continue;
    w.marked[a] = 1;
    r.relaxed_plan.push_back(a);
    for (CondId d : g.flat_conditions(a)) stack.push_back(d);
  }
  std::sort(r.relaxed_plan.begin(), r.relaxed_plan.end(),
            [&](ActionId a, ActionId b) { return w.reach_order[a] < w.reach_order[b]; });
  r.h_ff = 0;
  for (ActionId a : r.relaxed_plan) r.h_ff += g.cost(a);
  return r;
}

}  // namespace htamp::task
