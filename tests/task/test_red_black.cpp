// The red-black heuristic (task/reachability.hpp, red_black_value) against h_FF on the detour
// world (toy_domains.hpp): where the delete relaxation misleads greedy search, and where keeping
// the hand, the switch and the fields single-valued does not.
#include <catch2/catch.hpp>

#include "htamp/task/task.hpp"
#include "task/toy_domains.hpp"

using namespace htamp::task;
using W = toy::DetourWorld;

namespace {

// The only plan: throw the switch, fetch the block, set it down in the middle, throw the switch
// back, carry the block on.
const std::vector<ActionSpec<int>> detour_plan{
    {W::press, {1}}, {W::move, {1, 0}}, {W::pick, {0}},  {W::carry, {0, 1}}, {W::place, {1}},
    {W::press, {0}}, {W::pick, {1}},    {W::carry, {1, 2}}, {W::place, {2}}};

double h_of(const ReachabilityGraph<W>& g, Problem<W>& p, const State& s, HeuristicKind kind) {
  RelaxedResult r = relaxed_reachability(g, p, s, kind);
  if (kind == HeuristicKind::RedBlack) r.h_rb = red_black_value(g, p, s, r);
  return r.value(kind);
}

/// h along the plan, over a graph holding every ground action of the world.
std::vector<double> h_along_plan(const W& w, HeuristicKind kind) {
  Problem<W> p(w);
  ReachabilityGraph<W> g(p);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (a != b && (a == 1 || b == 1)) {
        g.add_action(p.instantiate({W::move, {a, b}}));
        g.add_action(p.instantiate({W::carry, {a, b}}));
      }
  for (int l = 0; l < 3; ++l) {
    g.add_action(p.instantiate({W::pick, {l}}));
    g.add_action(p.instantiate({W::place, {l}}));
  }
  for (int v = 0; v < 2; ++v) g.add_action(p.instantiate({W::press, {v}}));
  std::vector<double> hs;
  State s = p.initial_state();
  auto oracle = p.oracle();
  for (const auto& step : detour_plan) {
    hs.push_back(h_of(g, p, s, kind));
    const ActionInstance a = p.instantiate(step);
    REQUIRE(applicable(a, s, oracle));
    s = apply(a, std::move(s));
  }
  REQUIRE(p.goal_holds(s));
  hs.push_back(h_of(g, p, s, kind));
  return hs;
}

/// Plans the detour world and requires a plan that replays to the goal in the detour's 9 actions.
HbfResult<W::Value> solve_detour(const HbfParams& params, std::uint64_t seed = 1) {
  const W w;
  htamp::Rng rng(seed);
  auto r = plan_hbf(w, params, rng, htamp::StopCondition::after_iterations(5000));
  REQUIRE(r.solved());
  const auto replay = replay_plan(w, r.plan);
  CHECK(replay.valid);
  CHECK(replay.reaches_goal);
  CHECK(r.plan.size() == detour_plan.size());
  return r;
}

}  // namespace

TEST_CASE("Red-black: on the detour world the repair sees the set-down and the second press that h_FF misses",
          "[task][heuristic][redblack]") {
  const W w;
  const std::vector<double> ff = h_along_plan(w, HeuristicKind::FF);
  const std::vector<double> rb = h_along_plan(w, HeuristicKind::RedBlack);
  CAPTURE(ff, rb);
  REQUIRE(ff.size() == detour_plan.size() + 1);
  // h_FF from the start: press, walk, pick, walk, place (5 of the 9 actions).
  CHECK(ff[0] == 5.0);
  // Red-black: the same plan replayed with one hand and one switch position. The walk to the near
  // room finds the field on and the hand full, so the repair sets the block down and presses the
  // switch back: 7 of the true 9 (the robot's room stays red, so the walk back is not seen).
  CHECK(rb[0] == 7.0);
  for (std::size_t i = 0; i < ff.size(); ++i) CHECK(rb[i] >= ff[i]);  // repairs only add actions
  CHECK(rb.back() == 0.0);
  // Once the switch is back (step 6) nothing needs repairing: the two agree.
  for (std::size_t i = 6; i < ff.size(); ++i) CHECK(rb[i] == ff[i]);
  // Without black variables, RedBlack is h_FF.
  W all_red;
  all_red.black = false;
  CHECK(h_along_plan(all_red, HeuristicKind::RedBlack) == ff);
}

TEST_CASE("Red-black: h_FF misleads enforced hill climbing on the detour world, the red-black heuristic does not",
          "[task][heuristic][redblack][hbf]") {
  const W w;
  auto solve = [&](SearchControl c, HeuristicKind k) {
    HbfParams params;
    params.search = c;
    params.heuristic = k;
    htamp::Rng rng(1);
    auto r = plan_hbf(w, params, rng, htamp::StopCondition::after_iterations(5000));
    REQUIRE(r.solved());
    const auto replay = replay_plan(w, r.plan);
    REQUIRE(replay.valid);
    REQUIRE(replay.reaches_goal);
    return r;
  };
  // Enforced hill climbing with h_FF commits to a state whose plateau holds nothing better (every
  // sampler runs dry) and needs the complete fallback; with red-black the climb gets there itself.
  const auto ehc_ff = solve(SearchControl::EnforcedHillClimbing, HeuristicKind::FF);
  const auto ehc_rb = solve(SearchControl::EnforcedHillClimbing, HeuristicKind::RedBlack);
  CHECK(ehc_ff.stats.fallbacks == 1);
  CHECK(ehc_rb.stats.fallbacks == 0);
  // Deferred greedy best-first search finds the 9-action plan with either, evaluating no more
  // states with red-black.
  const auto gbfs_ff = solve(SearchControl::DeferredBestFirst, HeuristicKind::FF);
  const auto gbfs_rb = solve(SearchControl::DeferredBestFirst, HeuristicKind::RedBlack);
  INFO("expansions: h_FF " << gbfs_ff.stats.expansions << ", red-black " << gbfs_rb.stats.expansions);
  CHECK(gbfs_rb.stats.expansions <= gbfs_ff.stats.expansions);
  CHECK(gbfs_ff.plan.size() == detour_plan.size());
  CHECK(gbfs_rb.plan.size() == detour_plan.size());
}

TEST_CASE("Red-black beside h_FF: the deferred search with both heuristics taking turns finds the detour",
          "[task][heuristic][redblack][hbf][open-lists]") {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    HbfParams params;
    params.search = SearchControl::DeferredBestFirst;
    params.heuristic = HeuristicKind::FF;
    params.alternate_heuristic = HeuristicKind::RedBlack;
    solve_detour(params, seed);
  }
}

TEST_CASE("Enforced hill climbing hands a stalled round to the deferred search, with its fallback heuristic",
          "[task][hbf]") {
  const W w;
  // h_FF's climb on the detour world sits on a plateau (the previous test: its samplers run dry
  // and it falls back). A stall limit of one expansion hands over at once: counted as a stall,
  // solved by the deferred search with red-black, the same 9-action plan as that search alone.
  HbfParams params;
  params.search = SearchControl::EnforcedHillClimbing;
  params.heuristic = HeuristicKind::FF;
  params.ehc_stall_expansions = 1;
  params.ehc_fallback_heuristic = HeuristicKind::RedBlack;
  const auto r = solve_detour(params);
  CHECK(r.stats.stalls == 1);
  CHECK(r.stats.fallbacks == 1);
  // Without the limit the climb keeps to its own rounds: no stall.
  params.ehc_stall_expansions = 0;
  htamp::Rng rng2(1);
  const auto climb = plan_hbf(w, params, rng2, htamp::StopCondition::after_iterations(5000));
  REQUIRE(climb.solved());
  CHECK(climb.stats.stalls == 0);
}

TEST_CASE("A deferred search that starts new trees after stalls still finds the detour, and its plan replays",
          "[task][hbf][restart]") {
  // h_FF's deferred search on the detour world stays on a plateau for a while (the test above); a
  // stall limit of two expansions starts new trees from the initial state beside the first. The
  // plan comes from whichever tree reaches the goal, through its own nodes.
  HbfParams params;
  params.search = SearchControl::DeferredBestFirst;
  params.heuristic = HeuristicKind::FF;
  params.restart_stall_expansions = 2;
  CHECK(solve_detour(params).stats.restarts >= 1);
}

TEST_CASE("Red-black: the graph lists exactly the actions that assign a black variable, by id",
          "[task][heuristic][redblack]") {
  const W w;
  Problem<W> p(w);
  ReachabilityGraph<W> g(p);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      if (a != b && (a == 1 || b == 1)) g.add_action(p.instantiate({W::move, {a, b}}));
  for (int l = 0; l < 3; ++l) g.add_action(p.instantiate({W::pick, {l}}));
  for (int v = 0; v < 2; ++v) g.add_action(p.instantiate({W::press, {v}}));
  std::vector<ActionId> expected;
  for (ActionId a = 0; a < g.actions().size(); ++a)
    for (const auto& e : g.actions()[a].eff)
      if (p.black_variables()[e.var]) {
        expected.push_back(a);
        break;
      }
  CHECK(g.black_changers() == expected);
  CHECK(expected.size() == 5);  // the picks (the hand) and the presses (the switch); no walk
}
