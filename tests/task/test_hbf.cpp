// The HBF planner on the toy domains: both search controls, non-monotonic and unsolvable problems,
// budgets, cancel, determinism. Every returned plan is replayed from the initial state.
#include <catch2/catch.hpp>

#include <atomic>

#include "htamp/task/task.hpp"
#include "task/toy_domains.hpp"

using namespace htamp::task;
using htamp::Status;

namespace {

/// Replays the plan with a fresh Problem (re-deriving con/eff, re-evaluating tests) and checks
/// that the planner's recorded states agree.
template <class D>
void require_valid(const D& d, const HbfResult<typename D::Value>& r) {
  REQUIRE(r.status == Status::Solved);
  const auto replay = replay_plan(d, r.plan);
  INFO("failed step " << replay.failed_step << " of " << r.plan.size());
  REQUIRE(replay.failed_step == r.plan.size());
  REQUIRE(replay.reaches_goal);
  REQUIRE(replay.valid);
  REQUIRE(r.states.size() == r.plan.size() + 1);
  CHECK(replay.states == r.states);
}

template <class D>
HbfResult<typename D::Value> solve(const D& d, SearchControl control, std::uint64_t seed = 1,
                                   std::size_t max_expansions = 5000) {
  HbfParams params;
  params.search = control;
  htamp::Rng rng(seed);
  return plan_hbf(d, params, rng, htamp::StopCondition::after_iterations(max_expansions));
}

/// Two objects into a region narrower than their spacing: unsolvable, and the samplers never run dry.
toy::LineWorld unsolvable_line_world() {
  auto w = toy::LineWorld::pick_place(2);
  w.region_hi = w.region_lo + 0.5;
  return w;
}

int count(const std::vector<std::string>& names, const std::string& n) {
  return static_cast<int>(std::count(names.begin(), names.end(), n));
}

}  // namespace

TEST_CASE("HBF solves reverse-tower blocks worlds with both search controls", "[task][hbf][blocks]") {
  for (int n : {2, 3, 5}) {
    const auto w = toy::BlocksWorld::reverse_tower(n);
    for (SearchControl c : {SearchControl::DeferredBestFirst, SearchControl::EnforcedHillClimbing}) {
      INFO("n = " << n << ", control " << static_cast<int>(c));
      const auto r = solve(w, c);
      require_valid(w, r);
      // 2 actions per block at least: each block is moved once (the bottom block too).
      CHECK(r.plan.size() >= static_cast<std::size_t>(2 * n));
      CHECK(r.stats.expansions > 0);
      CHECK(r.stats.graph_actions > 0);
    }
  }
}

TEST_CASE("HBF solves 1-D continuous pick-and-place into a region with both search controls", "[task][hbf][line]") {
  for (int n : {1, 3}) {
    const auto w = toy::LineWorld::pick_place(n);
    for (SearchControl c : {SearchControl::DeferredBestFirst, SearchControl::EnforcedHillClimbing}) {
      INFO("n = " << n << ", control " << static_cast<int>(c));
      const auto r = solve(w, c);
      require_valid(w, r);
      CHECK(count(r.plan_names, "pick") >= n);
      CHECK(count(r.plan_names, "place") >= n);
      // Each object ends inside the goal region.
      for (int i = 0; i < n; ++i) {
        const auto& o = r.states.back()[w.obj(i)];
        REQUIRE(o);
        CHECK(std::get<double>(*o) >= w.region_lo);
        CHECK(std::get<double>(*o) <= w.region_hi);
      }
      CHECK(r.stats.by_sampler.count("place in region") == 1);
      CHECK(r.stats.by_template[toy::LineWorld::pick].new_actions >= static_cast<std::size_t>(n));
    }
  }
}

TEST_CASE("HBF solves the non-monotonic gate world: press, carry, come back, release", "[task][hbf][gate]") {
  for (int n : {1, 2}) {
    const auto w = toy::GateWorld::make(n);
    const auto r = solve(w, SearchControl::DeferredBestFirst);
    require_valid(w, r);
    CHECK(count(r.plan_names, "press_down") >= 1);
    CHECK(count(r.plan_names, "press_release") >= 1);
    // b leaves its initial (and goal) value 0 somewhere along the plan, and comes back to it.
    bool pressed = false;
    for (const auto& s : r.states) pressed = pressed || (s[w.b()] && std::get<int>(*s[w.b()]) == 1);
    CHECK(pressed);
    CHECK(std::get<int>(*r.states.back()[w.b()]) == 0);
  }
}

TEST_CASE("HBF solves the gate world with enforced hill climbing too", "[task][hbf][gate]") {
  const auto w = toy::GateWorld::make(1);
  const auto r = solve(w, SearchControl::EnforcedHillClimbing);
  require_valid(w, r);
}

TEST_CASE("Heuristic variants h_add and h_max also solve", "[task][hbf]") {
  const auto w = toy::BlocksWorld::reverse_tower(3);
  for (HeuristicKind k : {HeuristicKind::Add, HeuristicKind::Max}) {
    HbfParams params;
    params.heuristic = k;
    htamp::Rng rng(3);
    const auto r = plan_hbf(w, params, rng, htamp::StopCondition::after_iterations(20000));
    require_valid(w, r);
  }
}

TEST_CASE("An unsolvable discrete problem ends with NoSolution and its statistics", "[task][hbf][noplan]") {
  // 0 on 1 and 1 on 0: reachable under the delete relaxation, impossible in fact.
  toy::BlocksWorld w;
  w.init_below = {toy::BlocksWorld::table, toy::BlocksWorld::table, toy::BlocksWorld::table};
  w.goal_below = {1, 0, toy::BlocksWorld::any};
  htamp::Rng rng(1);
  const auto r = plan_hbf(w, HbfParams{}, rng, htamp::StopCondition::after_iterations(100000));
  CHECK(r.status == Status::NoSolution);
  CHECK(r.plan.empty());
  CHECK(r.stats.expansions > 1);
  CHECK(r.stats.generated > 1);
  CHECK(r.stats.sampler_calls > 0);
  CHECK(r.stats.graph_actions > 0);
  CHECK(r.stats.initial_h < infinity);  // the relaxation thinks it is solvable
}

TEST_CASE("An unsolvable continuous problem ends at the budget without a plan", "[task][hbf][noplan]") {
  const auto w = unsolvable_line_world();
  HbfParams params;
  params.samples_per_evaluation = 8;
  htamp::Rng rng(1);
  const auto r = plan_hbf(w, params, rng, htamp::StopCondition::after_iterations(150));
  CHECK(r.status == Status::Stopped);
  CHECK(r.plan.empty());
  CHECK(r.stats.expansions == 150);
  CHECK(r.stats.reexpansions > 0);
  CHECK(r.stats.sampler_calls > 0);
  CHECK(r.stats.by_sampler.at("place in region").calls > 0);
}

TEST_CASE("A stalled deferred search starts again, the stall limit doubled each time", "[task][hbf][restart]") {
  // h stops improving on an unsolvable problem, so the search stalls.
  const auto w = unsolvable_line_world();
  HbfParams params;
  params.samples_per_evaluation = 8;
  htamp::Rng rng(1);
  const auto plain = plan_hbf(w, params, rng, htamp::StopCondition::after_iterations(150));
  CHECK(plain.stats.restarts == 0);
  // Stalls of 10, 20, 40 expansions fit in 150, one of 80 more does not.
  params.restart_stall_expansions = 10;
  htamp::Rng rng2(1);
  const auto r = plan_hbf(w, params, rng2, htamp::StopCondition::after_iterations(150));
  CHECK(r.status == Status::Stopped);
  CHECK(r.stats.expansions == 150);
  CHECK(r.stats.restarts >= 1);
  CHECK(r.stats.restarts <= 3);
  // Each restart evaluates the initial state again.
  CHECK(r.stats.reexpansions >= r.stats.restarts);
}

TEST_CASE("Same seed, same plan", "[task][hbf][determinism]") {
  const auto w = toy::LineWorld::pick_place(3);
  const auto a = solve(w, SearchControl::DeferredBestFirst, 42);
  const auto b = solve(w, SearchControl::DeferredBestFirst, 42);
  require_valid(w, a);
  CHECK(a.plan == b.plan);
  CHECK(a.states == b.states);
  CHECK(a.stats.expansions == b.stats.expansions);
  CHECK(a.stats.sampler_calls == b.stats.sampler_calls);
  const auto g1 = solve(toy::GateWorld::make(2), SearchControl::DeferredBestFirst, 7);
  const auto g2 = solve(toy::GateWorld::make(2), SearchControl::DeferredBestFirst, 7);
  CHECK(g1.plan == g2.plan);
}

TEST_CASE("Cancel hook, time budget and progress callback", "[task][hbf][control]") {
  const auto w = toy::BlocksWorld::reverse_tower(4);
  std::atomic<bool> cancel{true};
  htamp::Rng rng(1);
  const auto cancelled = plan_hbf(w, HbfParams{}, rng, htamp::StopCondition{}.set_cancel_flag(&cancel));
  CHECK(cancelled.status == Status::Cancelled);
  CHECK(cancelled.plan.empty());

  const auto timed_out = plan_hbf(w, HbfParams{}, rng, htamp::StopCondition::after_seconds(0.0));
  CHECK(timed_out.status == Status::Stopped);

  HbfParams params;
  params.progress_every = 1;
  std::size_t calls = 0, last_expansions = 0;
  const auto r = plan_hbf(w, params, rng, htamp::StopCondition::after_iterations(5000), [&](const HbfProgress& p) {
    ++calls;
    CHECK(p.stats.expansions >= last_expansions);
    last_expansions = p.stats.expansions;
  });
  require_valid(w, r);
  // After every expansion that did not end the search, then once at the end.
  CHECK(calls == r.stats.expansions);
}

TEST_CASE("Sampled actions are reused across states, not resampled", "[task][hbf][reuse]") {
  // Blocks-world samplers enumerate their achievers once: the actions sampled while one state was
  // evaluated are offered again as successors of later states, through the shared graph.
  const auto w = toy::BlocksWorld::reverse_tower(4);
  HbfParams params;
  params.helpful_macros = false;  // one action per step: many evaluations share the graph
  htamp::Rng rng(1);
  const auto r = plan_hbf(w, params, rng, htamp::StopCondition::after_iterations(5000));
  require_valid(w, r);
  // Successors proposed from a later state through actions sampled for an earlier one.
  std::size_t reused = 0;
  for (const auto& t : r.stats.by_template) reused += t.reused;
  CHECK(r.stats.evaluations > 1);
  CHECK(reused > 0);
  CHECK(r.stats.test_evaluations == 0);  // no tests in the blocks world
}

TEST_CASE("Helpful macros carry the search several actions per step", "[task][hbf][macros]") {
  // Every step of a plan is a transition out of a state the search expanded. With macros, one
  // expansion's successor may be a chain of relaxed-plan actions, so the plan grows longer than
  // the expansions that found it; without them it cannot.
  const auto w = toy::BlocksWorld::reverse_tower(6);
  HbfParams params;
  params.search = SearchControl::EnforcedHillClimbing;
  htamp::Rng rng(1);
  params.helpful_macros = true;
  const auto with = plan_hbf(w, params, rng, htamp::StopCondition::after_iterations(5000));
  require_valid(w, with);
  CHECK(with.stats.macros > 0);
  CHECK(with.plan.size() > with.stats.expansions);
  params.helpful_macros = false;
  htamp::Rng rng2(1);
  const auto without = plan_hbf(w, params, rng2, htamp::StopCondition::after_iterations(5000));
  require_valid(w, without);
  CHECK(without.stats.macros == 0);
  CHECK(without.plan.size() <= without.stats.expansions);
}

// The anytime search's cost bound (HbfParams::cost_bound): no successor whose path costs the bound
// or more is generated, so a plan found under it is cheaper, and a bound below the cheapest plan
// leaves none. Each reverse-tower block must move at least once (two actions).
TEST_CASE("A cost bound prunes: only plans cheaper than it are found", "[task][hbf][anytime]") {
  const auto w = toy::BlocksWorld::reverse_tower(3);
  for (SearchControl c : {SearchControl::DeferredBestFirst, SearchControl::EnforcedHillClimbing}) {
    INFO("control " << static_cast<int>(c));
    const auto first = solve(w, c);
    require_valid(w, first);
    CHECK(first.bound_cost == Approx(static_cast<double>(first.plan.size())));  // unit costs
    HbfParams params;
    params.search = c;
    params.cost_bound = first.bound_cost;
    htamp::Rng rng(2);
    const auto cheaper = plan_hbf(w, params, rng, htamp::StopCondition::after_iterations(5000));
    if (cheaper.solved()) {
      require_valid(w, cheaper);
      CHECK(cheaper.bound_cost < first.bound_cost);
    } else {
      CHECK(cheaper.status == Status::NoSolution);
    }
    params.cost_bound = 5.0;  // below the 6 actions any plan needs
    htamp::Rng rng2(1);
    const auto none = plan_hbf(w, params, rng2, htamp::StopCondition::after_iterations(5000));
    CHECK_FALSE(none.solved());
    CHECK(none.stats.pruned_by_cost > 0);
  }
}

namespace {

// LineWorld with HBF's deferred evaluation (domain requirement 11): a place's geometry is
// computed only when the search applies it, and a place at a pose in [refused_lo, refused_hi]
// then turns out infeasible (as a standing trajectory that the RRT cannot find would).
struct RefinedLineWorld : toy::LineWorld {
  double refused_lo = 0, refused_hi = 0;
  mutable std::size_t refined = 0, refused = 0;
  Refinement refine(const ActionSpec<Value>& a, SampleContext&) const {
    if (a.template_id != place) return Refinement::Unchanged;
    ++refined;
    const double p = num(a.args[1]);
    if (p < refused_lo || p > refused_hi) return Refinement::Refined;
    ++refused;
    return Refinement::Infeasible;
  }
};
static_assert(refinable_domain<RefinedLineWorld>);
static_assert(!refinable_domain<toy::LineWorld>);

}  // namespace

TEST_CASE("Refinement: actions that turn out infeasible when applied are dropped, and the search goes on",
          "[task][hbf][refine]") {
  for (const SearchControl control : {SearchControl::DeferredBestFirst, SearchControl::EnforcedHillClimbing}) {
    for (const std::uint64_t seed : {1, 2, 3}) {
      RefinedLineWorld w{toy::LineWorld::pick_place(2)};
      // The region is [6, 12]: places in its first two thirds are refused once applied.
      w.refused_lo = w.region_lo;
      w.refused_hi = w.region_lo + 4.0;
      const auto r = solve(w, control, seed);
      INFO("control " << static_cast<int>(control) << " seed " << seed);
      require_valid(w, r);
      for (const auto& step : r.plan)
        if (step.template_id == toy::LineWorld::place) CHECK(toy::LineWorld::num(step.args[1]) > w.refused_hi);
      CHECK(w.refused > 0);
      CHECK(r.stats.refinement_failures == w.refused);
      CHECK(r.stats.refinements > 0);
      // Deferred: the places never applied, nor in a relaxed plan, were never refined.
      CHECK(w.refined < r.stats.by_template[toy::LineWorld::place].new_actions);
    }
  }
}
