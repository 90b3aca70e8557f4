#pragma once
// The HBF planner (Garrett, Lozano-Perez, Kaelbling, IROS 2015): forward heuristic search in the
// hybrid state space, where each state's evaluation first grows the shared backward reachability
// graph with the samplers (grow_backward_graph), then computes relaxed forward reachability from
// the state (relaxed_reachability: h_FF, helpful actions), then proposes successors (helpful macros,
// helpful actions, the other applicable actions of the graph). Two search controls: deferred greedy
// best-first search (the paper's default) and enforced hill climbing, which finishes with the
// former when a plateau is exhausted.

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <queue>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "htamp/core/random.hpp"
#include "htamp/core/status.hpp"
#include "htamp/core/stop.hpp"
#include "htamp/task/action.hpp"
#include "htamp/task/domain.hpp"
#include "htamp/task/problem.hpp"
#include "htamp/task/reachability.hpp"

namespace htamp::task {

enum class SearchControl { DeferredBestFirst, EnforcedHillClimbing };

struct HbfParams {
  SearchControl search = SearchControl::DeferredBestFirst;
  HeuristicKind heuristic = HeuristicKind::FF;
  /// Sampler calls allowed while evaluating one state (the per-evaluation budget).
  std::size_t samples_per_evaluation = 64;
  /// Wall time allowed for sampling while evaluating one state.
  double seconds_per_evaluation = infinity;
  /// Budget handed to each sampler call (SampleContext::budget).
  double seconds_per_sample = infinity;
  /// Successors by chains of consecutively applicable relaxed-plan actions, longest first.
  bool helpful_macros = true;
  std::size_t max_macros = 4;
  /// Only helpful actions and macros as successors (faster, but incomplete).
  bool helpful_only = false;
  /// On every this-many-th re-expansion of a state, new samples for every condition of the graph
  /// (otherwise for the relaxed plan's conditions only); 0: never.
  std::size_t full_round_every = 4;
  /// Refinable domains (domain requirement 11): refine the actions of each evaluated state's
  /// relaxed plan, so that h counts refined actions only (a state through an unrefined action is
  /// refined before it is used in any case).
  bool refine_relaxed_plan = true;
  /// Enforced hill climbing: a round takes the preferred successors (helpful macros and actions)
  /// breadth-first before the others, giving the others one turn in every this many (0: one
  /// breadth-first queue of all, FF's order without its pruning). The escape from a plateau is
  /// mostly a chain of relaxed-plan steps, each state's own, a few levels deep; taken level by
  /// level among all successors it is reached only after every walk to every sampled stance.
  std::size_t ehc_other_turn_every = 4;
  /// Enforced hill climbing: a round that has expanded this many states without finding a better
  /// h hands over to deferred best-first search from the start, over the same graph (0: never).
  /// A round ends on its own only when its samplers run dry, which a sampler of poses in a region
  /// never does, so without this a climb stuck on a plateau runs to the time limit.
  std::size_t ehc_stall_expansions = 0;
  /// The heuristic of that hand-over (and of the hand-over of an exhausted plateau); unset: the
  /// climb's own.
  std::optional<HeuristicKind> ehc_fallback_heuristic;
  /// Deferred search: an open list of the preferred successors (helpful macros and actions) beside
  /// the one of all, taking turns, and this many extra turns for it whenever h improves.
  bool preferred_list = true;
  std::size_t preferred_boost = 1000;
  /// Deferred search: a third open list, type-based exploration over (h, depth) buckets.
  bool type_based_exploration = true;
  /// Deferred search: a second heuristic, with its own list of all successors and of the preferred
  /// ones (boosted when it improves), taking turns with those of `heuristic` (multi-heuristic
  /// alternation, Roeger and Helmert, ICAPS 2010). E.g. RedBlack beside FF: the relaxed plan is
  /// computed once and repaired for the black variables, so the second value costs little.
  std::optional<HeuristicKind> alternate_heuristic;
  /// Deferred search: a re-queued state's key is its h plus this times its expansion count.
  double reexpansion_penalty = 1.0;
  /// Deferred search: after this many expansions in a row with neither h nor h2 better than the
  /// best so far, start another tree from the initial state beside the first, with the limit
  /// doubled for the next time (0: never). The keys of the states queued early were computed
  /// from the few samples there were then, and a long stall says they mislead: the visited states
  /// are forgotten, so each state the new tree reaches is evaluated again over the graph grown
  /// since. The older trees' entries stay in the lists, so a plateau about to be left still is
  /// (restarts against heavy-tailed run times: Gomes, Selman and Kautz, AAAI 1998).
  std::size_t restart_stall_expansions = 0;
  /// The plan found loses its loops (`loop_free`): steps that bring the state back to one it had.
  bool drop_plan_loops = true;
  /// Call the progress callback every this many expansions (0: never).
  std::size_t progress_every = 0;
  /// Anytime search: a successor whose path from the start costs this much or more (the actions'
  /// `bound_cost` summed) is not generated, so only plans cheaper than an incumbent are found
  /// (PDDLStream's success_cost). Infinity: no bound.
  double cost_bound = infinity;
};

struct HbfStats {
  std::size_t expansions = 0;    ///< states popped and evaluated (re-expansions included)
  std::size_t evaluations = 0;
  std::size_t reexpansions = 0;
  std::size_t fallbacks = 0;     ///< enforced hill climbing: plateaus exhausted or stalled, finished by deferred GBFS
  std::size_t stalls = 0;        ///< of those, rounds that reached HbfParams::ehc_stall_expansions
  std::size_t restarts = 0;      ///< deferred search: new trees from the initial state (HbfParams::restart_stall_expansions)
  std::size_t generated = 0;     ///< new search states
  std::size_t duplicate_states = 0;
  std::size_t macros = 0;        ///< helpful macros proposed
  std::size_t loop_steps_dropped = 0;  ///< steps of the plan found that brought a state back (drop_plan_loops)
  std::size_t pruned_by_cost = 0;      ///< successors not generated under HbfParams::cost_bound
  std::size_t refinements = 0;         ///< actions a refinement changed or refused (domain requirement 11)
  std::size_t refinement_failures = 0; ///< of those, infeasible (dropped from the graph)
  std::size_t refined_states_dropped = 0;  ///< states not used: an action on the way failed, or no longer applied
  std::size_t sampler_calls = 0, samples_produced = 0, duplicate_samples = 0, sampler_failures = 0;
  std::size_t graph_actions = 0, graph_conditions = 0, samplers = 0;
  std::size_t test_evaluations = 0, test_cache_hits = 0;
  double initial_h = infinity, best_h = infinity;
  double seconds = 0, sampling_seconds = 0, heuristic_seconds = 0;
  std::map<std::string, SamplerStats> by_sampler;  ///< calls and time per sampler name
  std::vector<TemplateStats> by_template;          ///< samples per template
};

template <class Value>
struct HbfResult {
  Status status = Status::NoSolution;
  std::vector<ActionSpec<Value>> plan;   ///< the plan, as template + arguments (replayable)
  std::vector<std::string> plan_names;   ///< the template name of each step
  std::vector<ActionInstance> instances; ///< the plan's interned instances (con, eff)
  std::vector<std::vector<std::optional<Value>>> states;  ///< initial state, then after each step
  double bound_cost = 0;  ///< the plan's steps' bound_cost summed (what HbfParams::cost_bound bounds)
  HbfStats stats;

  bool solved() const noexcept { return status == Status::Solved; }
};

struct HbfProgress {
  const HbfStats& stats;
  std::size_t open = 0;
};
using HbfProgressCallback = std::function<void(const HbfProgress&)>;

/// The steps of a plan without its loops: where the state after step j is the state before step
/// i (i <= j), steps i to j go (a press the next press undoes, a walk there and back). Each kept
/// step starts from the very state it started from before, so the plan stays applicable and
/// reaches the same goal state. `apply(state, step)` is the state after step.
template <class S, class Step, class Apply, class Hash = std::hash<S>>
std::vector<Step> loop_free(const S& initial, const std::vector<Step>& steps, Apply apply, Hash hash = {}) {
  std::vector<S> states{initial};
  std::vector<Step> kept;
  std::unordered_map<S, std::size_t, Hash> first_seen(8, hash);  // lookups only
  first_seen.emplace(initial, 0);
  for (const Step& step : steps) {
    S next = apply(states.back(), step);
    if (const auto it = first_seen.find(next); it != first_seen.end()) {
      const std::size_t k = it->second;  // back where the plan was after k steps
      for (std::size_t i = k + 1; i < states.size(); ++i) first_seen.erase(states[i]);
      states.resize(k + 1);
      kept.resize(k);
      continue;
    }
    first_seen.emplace(next, states.size());
    states.push_back(std::move(next));
    kept.push_back(step);
  }
  return kept;
}

namespace detail {

/// stop.with_budget(seconds), where an infinite budget leaves `stop` as it is (a duration_cast of
/// infinity would overflow).
inline StopCondition within(const StopCondition& stop, double seconds) {
  return seconds < infinity ? stop.with_budget(seconds) : stop;
}

template <domain D>
class HbfSearch {
 public:
  using Value = typename D::Value;

  HbfSearch(const D& d, const HbfParams& params, Rng& rng, const StopCondition& stop, HbfProgressCallback cb)
      : problem_(d), graph_(problem_), params_(params), heuristic_(params.heuristic), rng_(rng), stop_(stop),
        progress_(std::move(cb)) {}

  HbfResult<Value> run() {
    nodes_.push_back({problem_.initial_state(), no_id, {}, 0, 0.0});
    if (problem_.goal_holds(nodes_[0].state)) return finish(Status::Solved, 0);
    return params_.search == SearchControl::DeferredBestFirst ? deferred_best_first() : enforced_hill_climbing();
  }

 private:
  struct Node {
    State state;
    std::uint32_t parent;
    std::vector<ActionId> via;  // graph actions from the parent (several for a macro)
    std::size_t expansions;
    double g;  // bound_cost of the path from the start
    bool refined = false;  // `via` refined and checked again (domain requirement 11)
  };
  struct Successor {
    std::vector<ActionId> via;
    State state;
    int tier;  // 0 helpful macro, 1 helpful action, 2 other applicable action
  };
  struct Evaluation {
    double h = infinity;
    double h2 = infinity;  // HbfParams::alternate_heuristic's value
    bool can_produce = false;
    std::vector<Successor> successors;
  };

  // --- HBF step 1: grow the backward reachability graph for state s -----------------------------
  // Active conditions call their samplers round-robin under the per-evaluation budget:
  //  (a) while the goal is relaxed-unreachable from s: the conditions not yet reached (the backward
  //      frontier; new actions bring new conditions, which become active in turn); once it is
  //      reachable: the not-yet-called samplers of the relaxed plan's conditions unsatisfied in s
  //      (the state-conditioned ones, e.g. a Move from this state's configuration);
  //  (b) on a re-expansion of s with a reachable goal: one round of new samples for those conditions,
  //      and every `full_round_every`-th time for every condition of the graph, then (a) again to
  //      connect them. So every state is re-expanded with new samples infinitely often (HBF's
  //      probabilistic completeness).
  RelaxedResult grow_backward_graph(const State& s, std::size_t previous_expansions) {
    const StopCondition eval_stop = within(stop_, params_.seconds_per_evaluation);
    std::size_t calls = 0;
    RelaxedResult r = relax(s);

    // One round over `focus`: least-called samplers first, then (while the goal is unreachable)
    // those of a frontier condition, then nearest the goal (rotated among equals for fairness
    // across evaluations), so that samplers that never run dry (poses in a region) do not starve
    // new conditions. True if the graph grew.
    using Focus = std::vector<std::pair<std::tuple<std::size_t, int, std::uint32_t>, SamplerId>>;  // ((calls, off frontier, depth), sampler)
    auto sample_round = [&](Focus& focus, bool& out_of_budget) {
      bool grew = false;
      if (focus.empty()) return false;
      std::rotate(focus.begin(), focus.begin() + static_cast<std::ptrdiff_t>(round_robin_++ % focus.size()),
                  focus.end());
      std::stable_sort(focus.begin(), focus.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      const auto t0 = Clock::now();
      for (const auto& [priority, id] : focus) {
        (void)priority;
        if (calls >= params_.samples_per_evaluation || eval_stop.should_stop()) {
          out_of_budget = true;
          break;
        }
        ++calls;
        ++stats_.sampler_calls;
        grew = graph_.call_sampler(id, rng_, within(eval_stop, params_.seconds_per_sample)) || grew;
      }
      stats_.sampling_seconds += seconds_since(t0);
      if (grew) r = relax(s);
      return grew;
    };
    // The samplers of s for a set of conditions; only_fresh skips samplers called before.
    // only_unreached (the goal is relaxed-unreachable from s): the conditions not reached, those
    // of the frontier first: the last unreached condition of a graph action (or of the goal), so
    // that reaching it extends what s reaches. In a state at a fresh stance every walk from it is
    // unreached; nearest the goal first, its budget went to walks no reached action leads to.
    auto samplers_of = [&](bool all, bool only_unreached, bool only_fresh) {
      Focus focus;
      const std::size_t nc = graph_.conditions().size();
      std::vector<char> seen(nc, 0), frontier;
      if (only_unreached) {
        frontier.assign(nc, 0);
        auto mark_last_unreached = [&](const std::vector<CondId>& cons) {
          CondId last = no_id;
          for (CondId c : cons) {
            if (r.cond_reached[c]) continue;
            if (last != no_id) return;  // two or more unreached
            last = c;
          }
          if (last != no_id) frontier[last] = 1;
        };
        mark_last_unreached(graph_.goal());
        for (ActionId a = 0; a < graph_.actions().size(); ++a) mark_last_unreached(graph_.action_conditions(a));
      }
      auto consider = [&](CondId c) {
        if (seen[c]) return;
        seen[c] = 1;
        const SamplerId id = graph_.sampler_for(c, s);
        const int off_frontier = !frontier.empty() && !frontier[c];
        if (!graph_.exhausted(id) && (!only_fresh || graph_.calls(id) == 0))
          focus.push_back({{graph_.calls(id), off_frontier, graph_.depth(c)}, id});
      };
      if (all || only_unreached) {
        for (CondId c = 0; c < nc; ++c)
          if (all || !r.cond_reached[c]) consider(c);
        return focus;
      }
      for (CondId c : graph_.goal())
        if (!r.cond_satisfied[c]) consider(c);
      for (ActionId a : r.relaxed_plan)
        for (CondId c : graph_.action_conditions(a))
          if (!r.cond_satisfied[c]) consider(c);
      return focus;
    };
    bool out_of_budget = false;
    auto phase_a = [&] {
      while (!out_of_budget) {
        auto focus = r.goal_reachable ? samplers_of(false, false, true) : samplers_of(false, true, false);
        if (focus.empty()) return;
        if (!sample_round(focus, out_of_budget) && r.goal_reachable) return;
      }
    };
    phase_a();
    if (previous_expansions > 0 && r.goal_reachable && !out_of_budget) {
      const bool all = params_.full_round_every > 0 && previous_expansions % params_.full_round_every == 0;
      auto focus = samplers_of(all, false, false);
      if (sample_round(focus, out_of_budget)) phase_a();
    }
    return r;
  }

  // --- HBF step 2: relaxed forward reachability and the heuristic --------------------------------
  RelaxedResult relax(const State& s) {
    const auto t0 = Clock::now();
    RelaxedResult r = relaxed_reachability(graph_, problem_, s, heuristic_, &stop_, &relax_ws_);
    stats_.heuristic_seconds += seconds_since(t0);
    return r;
  }

  // --- HBF step 3: successors: helpful macros, helpful actions, other applicable actions ---------
  Evaluation evaluate(const State& s, std::size_t previous_expansions) {
    ++stats_.evaluations;
    RelaxedResult r = grow_backward_graph(s, previous_expansions);
    if (params_.refine_relaxed_plan) refine_relaxed_plan(s, r);
    if ((heuristic_ == HeuristicKind::RedBlack || params_.alternate_heuristic == HeuristicKind::RedBlack) &&
        r.goal_reachable) {
      const auto t0 = Clock::now();
      r.h_rb = red_black_value(graph_, problem_, s, r);
      stats_.heuristic_seconds += seconds_since(t0);
    }
    const std::size_t this_evaluation = stats_.evaluations;
    sampled_in_.resize(graph_.actions().size(), this_evaluation);  // the actions just sampled
    Evaluation ev;
    ev.h = r.goal_reachable ? r.value(heuristic_) : infinity;
    if (params_.alternate_heuristic) ev.h2 = r.goal_reachable ? r.value(*params_.alternate_heuristic) : infinity;
    ev.can_produce = graph_.can_produce(s);
    const auto& actions = graph_.actions();
    auto oracle = problem_.oracle();

    std::vector<char> is_applicable(actions.size(), 0), is_helpful(actions.size(), 0);
    for (ActionId a : r.applicable) is_applicable[a] = 1;
    std::vector<ActionId> helpful;  // applicable actions of the relaxed plan, in its order
    for (ActionId a : r.relaxed_plan)
      if (is_applicable[a]) helpful.push_back(a), is_helpful[a] = 1;

    if (params_.helpful_macros) {
      // A macro: starting with a helpful action, append the first relaxed-plan action applicable
      // after the chain so far, composed with the algebra's compose(); longest chains first.
      std::vector<Successor> macros;
      for (std::size_t i = 0; i < helpful.size() && i < params_.max_macros; ++i) {
        ActionInstance m = actions[helpful[i]];
        std::vector<ActionId> chain{helpful[i]};
        State t = apply(m, s);
        std::vector<char> used(actions.size(), 0);
        used[helpful[i]] = 1;
        for (bool extended = true; extended;) {
          extended = false;
          for (ActionId a : r.relaxed_plan) {
            if (used[a] || !applicable(actions[a], t, oracle)) continue;
            auto c = compose(m, actions[a], oracle);
            HTAMP_ASSERT(c.has_value());
            m = std::move(*c);
            t = apply(actions[a], std::move(t));
            chain.push_back(a);
            used[a] = 1;
            extended = true;
            break;
          }
        }
        if (chain.size() < 2) continue;
        HTAMP_ASSERT(applicable(m, s, oracle) && apply(m, s) == t);
        macros.push_back({std::move(chain), std::move(t), 0});
      }
      std::stable_sort(macros.begin(), macros.end(),
                       [](const Successor& a, const Successor& b) { return a.via.size() > b.via.size(); });
      stats_.macros += macros.size();
      for (auto& m : macros) ev.successors.push_back(std::move(m));
    }
    for (ActionId a : helpful) ev.successors.push_back({{a}, apply(actions[a], s), 1});
    if (!params_.helpful_only)
      for (ActionId a : r.applicable)
        if (!is_helpful[a]) ev.successors.push_back({{a}, apply(actions[a], s), 2});
    // Reuse: successors through actions sampled while an earlier state was evaluated.
    for (const Successor& succ : ev.successors)
      for (ActionId a : succ.via)
        if (sampled_in_[a] < this_evaluation) {
          const TemplateId t = actions[a].template_id;
          if (reused_.size() <= t) reused_.resize(t + 1, 0);
          ++reused_[t];
        }
    return ev;
  }

  // --- HBF's deferred evaluation (domain requirement 11) ---------------------------------------
  // A state is used (evaluated, or taken as the goal) only once the actions that lead to it from
  // its parent are refined. An action that fails refinement is dead for good; one that a
  // refinement changed may answer its tests differently, so they are forgotten, and `via` is
  // applied again from the parent's state (the state may have been generated before one of its
  // actions was refined, through another state). False: the state must not be used (dropped).
  bool refine_node(std::uint32_t node) {
    if constexpr (!refinable_domain<D>) {
      return true;
    } else {
      if (node == 0 || nodes_[node].refined) return true;
      const auto& actions = graph_.actions();
      bool changed = false;
      for (ActionId a : nodes_[node].via) {
        if (!refine_action(a)) return drop_refined();
        changed = changed || graph_.changed(a);
      }
      if (changed) {
        auto oracle = problem_.oracle();
        State t = nodes_[nodes_[node].parent].state;
        for (ActionId a : nodes_[node].via) {
          if (!applicable(actions[a], t, oracle)) return drop_refined();
          t = apply(actions[a], std::move(t));
        }
      }
      nodes_[node].refined = true;
      return true;
    }
  }
  // Action a refined (once); false if it is dead.
  bool refine_action(ActionId a) {
    if constexpr (refinable_domain<D>) {
      if (graph_.refined(a)) return !graph_.dead(a);
      SampleContext ctx{rng_, within(stop_, params_.seconds_per_sample)};
      const auto t0 = Clock::now();
      const Refinement r = problem_.domain().refine(problem_.spec(graph_.actions()[a]), ctx);
      stats_.sampling_seconds += seconds_since(t0);
      graph_.set_refined(a, r);
      if (r != Refinement::Unchanged) ++stats_.refinements;
      if (r == Refinement::Infeasible) ++stats_.refinement_failures;
      if (r == Refinement::Refined) problem_.forget_tests_of(graph_.actions()[a].args);
      return r != Refinement::Infeasible;
    }
    return true;
  }
  // The heuristic of s counts on the actions of its relaxed plan: those are refined and s relaxed
  // again until its relaxed plan holds refined actions only (HbfParams::refine_relaxed_plan), so
  // that a stand-in's answers choose among the samples but do not decide h.
  void refine_relaxed_plan(const State& s, RelaxedResult& r) {
    if constexpr (refinable_domain<D>) {
      for (int round = 0; round < 8 && r.goal_reachable; ++round) {
        bool any = false;  // a refinement that changes what the relaxation sees
        for (ActionId a : r.relaxed_plan)
          if (!graph_.refined(a)) any = !refine_action(a) || graph_.changed(a) || any;
        if (!any) return;
        r = relax(s);
      }
    }
  }
  bool drop_refined() {
    ++stats_.refined_states_dropped;
    return false;
  }

  std::uint32_t add_node(std::uint32_t parent, Successor&& succ, double g) {
    nodes_.push_back({std::move(succ.state), parent, std::move(succ.via), 0, g});
    ++stats_.generated;
    return static_cast<std::uint32_t>(nodes_.size() - 1);
  }
  /// The path cost of `parent` extended by `via`; nullopt (counted) when it reaches cost_bound.
  std::optional<double> cost_within_bound(std::uint32_t parent, const std::vector<ActionId>& via) {
    double g = nodes_[parent].g;
    for (ActionId a : via) g += graph_.actions()[a].bound_cost;
    if (g < params_.cost_bound) return g;
    ++stats_.pruned_by_cost;
    return std::nullopt;
  }

  void report_progress(std::size_t open) {
    if (!progress_ || params_.progress_every == 0 || stats_.expansions % params_.progress_every != 0) return;
    refresh_stats();
    progress_(HbfProgress{stats_, open});
  }


  // --- Search control 1: deferred greedy best-first search ----------------------------------------
  // Children are queued with the parent's h and evaluated when popped (ties: helpful macros, then
  // helpful actions, then the rest). A state whose samplers can still produce is queued again
  // (key h + penalty * expansions), so it is re-expanded with new samples later: the probabilistic
  // completeness argument of HBF. A state whose evaluation ran out of budget before the goal became
  // relaxed-reachable is queued again with its old key instead of being treated as a dead end.
  // Three open lists take turns, as Fast Downward's alternation does (`alt` of `single(h)`,
  // `single(h, pref_only)` and `type_based([h, g])`):
  //  - every successor by h;
  //  - the preferred successors (helpful macros and actions) by h, boosted by `preferred_boost`
  //    turns whenever h improves;
  //  - type-based exploration (Xie, Mueller, Holte, AAAI 2014): a random entry of a random bucket
  //    of successors of equal (h, depth), which goes on down a plateau that the other two leave for
  //    the endless supply of new sampled states at its top;
  //  - with HbfParams::alternate_heuristic, every successor and the preferred ones by that value
  //    (`h2`), the latter boosted when h2 improves.
  // With HbfParams::restart_stall_expansions, a stall that long starts another tree from the
  // initial state, evaluated over the graph grown so far, beside the first.
  HbfResult<Value> deferred_best_first() {
    struct Entry {
      double key;
      int tier;
      std::uint64_t seq;
      std::uint32_t node;
      double k1, k2;  // the keys by h and by h2: `key` is the one of the list it is in
      bool operator>(const Entry& o) const { return std::tie(key, tier, seq) > std::tie(o.key, o.tier, o.seq); }
    };
    using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<>>;
    Queue open, preferred, open2, preferred2;
    const bool alternate = params_.alternate_heuristic.has_value();
    std::map<std::pair<double, std::uint32_t>, std::vector<Entry>> types;  // (h, depth) -> entries
    std::vector<char> taken;  // per entry (its seq): popped from one of the lists
    std::vector<std::uint32_t> depth(nodes_.size(), 0);
    std::unordered_map<State, std::uint32_t, StateHash> visited;  // lookups only
    auto push = [&](double key, double key2, int tier, std::uint32_t node, bool is_preferred, bool typed) {
      const Entry e{key, tier, taken.size(), node, key, key2};
      taken.push_back(0);
      open.push(e);
      if (is_preferred && params_.preferred_list) preferred.push(e);
      if (typed && params_.type_based_exploration) types[{e.key, depth[e.node]}].push_back(e);
      if (alternate) {
        const Entry e2{key2, tier, e.seq, node, key, key2};
        open2.push(e2);
        if (is_preferred && params_.preferred_list) preferred2.push(e2);
      }
    };
    auto pop_queue = [&](Queue& q) -> std::optional<Entry> {
      while (!q.empty()) {
        const Entry e = q.top();
        q.pop();
        if (!taken[e.seq]) return e;
      }
      return std::nullopt;
    };
    auto pop_type = [&]() -> std::optional<Entry> {
      while (!types.empty()) {
        auto it = std::next(types.begin(), static_cast<std::ptrdiff_t>(uniform_index(rng_, types.size())));
        auto& bucket = it->second;
        const std::size_t i = uniform_index(rng_, bucket.size());
        const Entry e = bucket[i];
        bucket[i] = bucket.back();
        bucket.pop_back();
        if (bucket.empty()) types.erase(it);
        if (!taken[e.seq]) return e;
      }
      return std::nullopt;
    };
    // Fast Downward's alternation: of the lists with entries, the one with the fewest turns so far.
    long turns[5] = {0, 0, 0, 0, 0};
    auto pop = [&]() -> std::optional<Entry> {
      bool has[5] = {!open.empty(), !preferred.empty(), !types.empty(), !open2.empty(), !preferred2.empty()};
      while (true) {
        int k = -1;
        for (int i = 0; i < 5; ++i)
          if (has[i] && (k < 0 || turns[i] < turns[k])) k = i;
        if (k < 0) return std::nullopt;
        ++turns[k];
        std::optional<Entry> e = k == 0   ? pop_queue(open)
                                 : k == 1 ? pop_queue(preferred)
                                 : k == 2 ? pop_type()
                                 : k == 3 ? pop_queue(open2)
                                          : pop_queue(preferred2);
        if (e) {
          taken[e->seq] = 1;
          return e;
        }
        has[k] = false;
      }
    };
    double best_h = infinity, best_h2 = infinity;
    // The first tree, and at each restart another from the initial state beside those before:
    // the visited states are forgotten, so each state the new tree reaches is evaluated again
    // over the graph grown since and queued by that value. The older trees' entries stay queued.
    const auto plant = [&] {
      visited.clear();
      best_h = best_h2 = infinity;
      visited.emplace(nodes_[0].state, 0);
      push(0.0, 0.0, 0, 0, false, false);
    };
    plant();
    std::size_t improved_at = stats_.expansions, stall_limit = params_.restart_stall_expansions;
    while (true) {
      if (stop_.should_stop(stats_.expansions)) return finish(stop_.stopped_status(), no_id);
      if (stall_limit > 0 && stats_.expansions - improved_at >= stall_limit) {
        ++stats_.restarts;
        stall_limit *= 2;
        improved_at = stats_.expansions;
        plant();
      }
      const std::optional<Entry> popped = pop();
      if (!popped) break;
      const Entry e = *popped;
      if (!refine_node(e.node)) {
        visited.erase(nodes_[e.node].state);  // another way to it may still work
        continue;
      }
      const bool reexpansion = nodes_[e.node].expansions > 0;
      Evaluation ev = evaluate(nodes_[e.node].state, nodes_[e.node].expansions);
      ++stats_.expansions;
      if (reexpansion) ++stats_.reexpansions;
      const std::size_t k = ++nodes_[e.node].expansions;
      if (e.node == 0 && k == 1) stats_.initial_h = ev.h;
      stats_.best_h = std::min(stats_.best_h, ev.h);
      if (ev.h < best_h || (alternate && ev.h2 < best_h2)) improved_at = stats_.expansions;
      if (ev.h < best_h) {
        if (best_h < infinity) turns[1] -= static_cast<long>(params_.preferred_boost);
        best_h = ev.h;
      }
      if (alternate && ev.h2 < best_h2) {
        if (best_h2 < infinity) turns[4] -= static_cast<long>(params_.preferred_boost);
        best_h2 = ev.h2;
      }
      // The budget ran out before the goal became relaxed-reachable: not a dead end, an unfinished
      // evaluation. It keeps the key it had, behind its peers, to be evaluated again later, and
      // so do its successors: a state-conditioned sampler may only produce from them (a walk
      // holding a block starts where it was picked), and the goal may be relaxed-reachable from
      // them when it is not from here. Queued at h = infinity they would never be reached.
      const bool unfinished = ev.h == infinity && ev.can_produce;
      const double penalty = params_.reexpansion_penalty * static_cast<double>(k);
      const double key = unfinished ? e.k1 + penalty : ev.h;
      const double key2 = unfinished ? e.k2 + penalty : ev.h2;
      for (Successor& succ : ev.successors) {
        if (visited.count(succ.state)) {
          ++stats_.duplicate_states;
          continue;
        }
        const std::optional<double> g = cost_within_bound(e.node, succ.via);
        if (!g) continue;
        const int tier = succ.tier;
        const std::uint32_t child = add_node(e.node, std::move(succ), *g);
        depth.push_back(depth[e.node] + 1);
        if (problem_.goal_holds(nodes_[child].state)) {
          if (refine_node(child)) return finish(Status::Solved, child);
          continue;
        }
        visited.emplace(nodes_[child].state, child);
        push(key, key2, tier, child, tier <= 1, true);
      }
      if (unfinished)
        push(key, key2, 3, e.node, false, false);
      else if (ev.can_produce)
        push(ev.h + penalty, ev.h2 + penalty, 3, e.node, false, false);
      report_progress(open.size());
    }
    return finish(Status::NoSolution, no_id);
  }

  // --- Search control 2: enforced hill climbing ---------------------------------------------------
  // Breadth-first from the current state until a state with a strictly better h is found, then commit
  // to it. Preferred successors (helpful macros and actions) first: states reached by them only are
  // taken before the others, which get every HbfParams::ehc_other_turn_every-th turn (FF prunes
  // the others; here they wait, so the round stays complete). The round's initial state stays
  // queued while its samplers can produce, so a plateau is left through new samples rather than
  // declared a dead end; an exhausted one hands over to deferred_best_first.
  HbfResult<Value> enforced_hill_climbing() {
    std::uint32_t current = 0;
    std::optional<double> best_h;
    std::optional<Evaluation> pending;  // the evaluation that made `current` the current state
    while (true) {
      // queues[0]: states reached from the current one by preferred successors only, in
      // breadth-first order; queues[1]: the others (a non-preferred step on the way), and the
      // current state's re-expansions. A state is on a preferred path if it came from queues[0]
      // or is the current state itself.
      std::array<std::deque<std::uint32_t>, 2> queues;
      queues[0].push_back(current);
      // States whose evaluation ran out of budget before the goal became relaxed-reachable (a
      // walk to a fresh stance, nothing sampled from it yet): taken again only when the round
      // holds nothing but its own state, which then takes turns with them. Taking them with the
      // rest slowed the puzzle's median by half; dropping them left a climb with its start alone.
      std::deque<std::pair<std::uint32_t, bool>> parked;  // (state, on a preferred path)
      std::size_t turn = 0, parked_turn = 0;
      // The next state and whether it is on a preferred path.
      auto pop = [&]() -> std::optional<std::pair<std::uint32_t, bool>> {
        const bool only_current =
            queues[0].empty() && (queues[1].empty() || (queues[1].size() == 1 && queues[1].front() == current));
        if (only_current && !parked.empty() && (parked_turn++ % 2 == 0 || queues[1].empty())) {
          const auto next = parked.front();
          parked.pop_front();
          return next;
        }
        const std::size_t every = params_.ehc_other_turn_every;
        int q = queues[0].empty() ? 1 : 0;
        if (every == 0 || (++turn % every == 0 && !queues[1].empty())) q = queues[1].empty() ? 0 : 1;
        if (queues[q].empty()) return std::nullopt;
        const std::uint32_t id = queues[q].front();
        queues[q].pop_front();
        return std::pair{id, q == 0 || id == current};
      };
      // Without preferred-first rounds every successor shares one queue (queues[1] stays empty).
      auto queue_of = [&](int tier) -> std::deque<std::uint32_t>& {
        return params_.ehc_other_turn_every == 0 || tier <= 1 ? queues[0] : queues[1];
      };
      std::unordered_set<State, StateHash> seen{nodes_[current].state};  // lookups only
      bool improved = false;
      const std::size_t round_start = stats_.expansions;
      while (!improved) {
        if (stop_.should_stop(stats_.expansions)) return finish(stop_.stopped_status(), no_id);
        if (params_.ehc_stall_expansions > 0 && stats_.expansions - round_start >= params_.ehc_stall_expansions) {
          ++stats_.stalls;
          break;  // handed over below, as an exhausted plateau is
        }
        const auto next = pop();
        if (!next) break;
        const auto [id, preferred] = *next;
        if (!refine_node(id)) {
          seen.erase(nodes_[id].state);
          continue;
        }
        Evaluation ev;
        if (id == current && pending) {
          ev = std::move(*pending);
          pending.reset();
        } else {
          const bool reexpansion = nodes_[id].expansions > 0;
          ev = evaluate(nodes_[id].state, nodes_[id].expansions);
          ++stats_.expansions;
          if (reexpansion) ++stats_.reexpansions;
          ++nodes_[id].expansions;
        }
        if (id == 0 && stats_.initial_h == infinity) stats_.initial_h = ev.h;
        stats_.best_h = std::min(stats_.best_h, ev.h);
        if (id == current && !best_h) best_h = ev.h;
        if (id != current && ev.h < best_h.value_or(infinity)) {
          current = id;
          best_h = ev.h;
          pending = std::move(ev);
          improved = true;
          break;
        }
        for (Successor& succ : ev.successors) {
          const std::optional<double> g = cost_within_bound(id, succ.via);
          if (!g) continue;
          if (!seen.insert(succ.state).second) {
            ++stats_.duplicate_states;
            continue;
          }
          // A state reached through a non-preferred step stays with the others.
          const int tier = preferred ? succ.tier : 2;
          const std::uint32_t child = add_node(id, std::move(succ), *g);
          if (problem_.goal_holds(nodes_[child].state)) {
            if (refine_node(child)) return finish(Status::Solved, child);
            seen.erase(nodes_[child].state);
            continue;
          }
          queue_of(tier).push_back(child);
        }
        if (id == current && ev.can_produce) queue_of(2).push_back(current);  // new samples after the rest
        else if (ev.h == infinity && ev.can_produce) parked.emplace_back(id, preferred);
        report_progress(queues[0].size() + queues[1].size());
      }
      if (!improved) {
        // The plateau is exhausted (the climb committed to a state whose reachable states, with
        // every sampler that could serve them run dry, hold nothing better) or the round stalled
        // (HbfParams::ehc_stall_expansions). That proves nothing about the problem, so finish
        // with the complete search from the start (as FF does), over the same graph.
        ++stats_.fallbacks;
        if (params_.ehc_fallback_heuristic) heuristic_ = *params_.ehc_fallback_heuristic;
        return deferred_best_first();
      }
    }
  }

  void refresh_stats() {
    stats_.seconds = seconds_since(t0_);
    stats_.graph_actions = graph_.actions().size();
    stats_.graph_conditions = graph_.conditions().size();
    stats_.samplers = graph_.sampler_count();
    stats_.test_evaluations = problem_.test_stats().evaluations;
    stats_.test_cache_hits = problem_.test_stats().cache_hits;
    stats_.by_sampler = graph_.sampler_stats();
    stats_.by_template = graph_.template_stats();
    for (std::size_t t = 0; t < stats_.by_template.size() && t < reused_.size(); ++t)
      stats_.by_template[t].reused = reused_[t];
    stats_.duplicate_samples = graph_.duplicate_samples();
    stats_.samples_produced = 0;
    stats_.sampler_failures = 0;
    for (const auto& [name, st] : stats_.by_sampler) {
      stats_.samples_produced += st.produced;
      stats_.sampler_failures += st.failures;
    }
  }

  /// The result; for Solved, the plan from the root to `goal_node`, re-applied to record the states.
  HbfResult<Value> finish(Status status, std::uint32_t goal_node) {
    // "No plan" is only a conclusion when nothing was cut short: a relaxation the stop condition
    // interrupted (h = infinity) proves nothing.
    if (status == Status::NoSolution && stop_.should_stop(stats_.expansions)) status = stop_.stopped_status();
    HbfResult<Value> res;
    res.status = status;
    if (status == Status::Solved) {
      std::vector<ActionId> ids;
      for (std::uint32_t n = goal_node; n != 0; n = nodes_[n].parent)
        ids.insert(ids.begin(), nodes_[n].via.begin(), nodes_[n].via.end());
      auto oracle = problem_.oracle();
      if (params_.drop_plan_loops) {
        const std::size_t before = ids.size();
        ids = loop_free(problem_.initial_state(), ids,
                        [&](const State& x, ActionId a) { return apply(graph_.actions()[a], x); }, StateHash{});
        stats_.loop_steps_dropped = before - ids.size();
      }
      State s = problem_.initial_state();
      res.states.push_back(problem_.typed(s));
      for (ActionId a : ids) {
        const ActionInstance& inst = graph_.actions()[a];
        HTAMP_CHECK(applicable(inst, s, oracle), "internal: plan step not applicable");
        s = apply(inst, std::move(s));
        res.states.push_back(problem_.typed(s));
        res.bound_cost += inst.bound_cost;
        res.plan.push_back(problem_.spec(inst));
        res.plan_names.push_back(problem_.templates()[inst.template_id].name);
        res.instances.push_back(inst);
      }
      HTAMP_CHECK(problem_.goal_holds(s), "internal: plan does not reach the goal");
      if (status == Status::Solved) stats_.best_h = 0;
    }
    refresh_stats();
    res.stats = stats_;
    if (progress_) progress_(HbfProgress{stats_, 0});
    return res;
  }

  Problem<D> problem_;
  ReachabilityGraph<D> graph_;
  RelaxedWorkspace relax_ws_;  // relaxed_reachability's scratch, reused by every pass
  const HbfParams& params_;
  HeuristicKind heuristic_;  // params_.heuristic, until enforced hill climbing hands over
  Rng& rng_;
  const StopCondition& stop_;
  HbfProgressCallback progress_;
  HbfStats stats_;
  std::vector<std::size_t> sampled_in_;  // per graph action: the evaluation that sampled it
  std::vector<std::size_t> reused_;      // per template: TemplateStats::reused
  Clock::time_point t0_ = Clock::now();
  std::vector<Node> nodes_;
  std::size_t round_robin_ = 0;
};

}  // namespace detail

/// Plans with HBF. `stop` bounds the whole search (deadline, expansion cap via max_iterations, cancel
/// flag); `rng` is the only randomness (same seed, same plan). Status: Solved (plan, states),
/// NoSolution (the search space and every sampler exhausted), Stopped or Cancelled (stop fired).
template <domain D>
HbfResult<typename D::Value> plan_hbf(const D& d, const HbfParams& params, Rng& rng,
                                      const StopCondition& stop = {}, HbfProgressCallback progress = {}) {
  detail::HbfSearch<D> search(d, params, rng, stop, std::move(progress));
  return search.run();
}

}  // namespace htamp::task
