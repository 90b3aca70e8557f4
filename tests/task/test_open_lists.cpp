// The deferred search's open lists (task/search.hpp), the list of all successors alone against
// the three taking turns; and loop_free, which takes a plan's loops out.
#include <catch2/catch.hpp>

#include "htamp/task/task.hpp"
#include "task/toy_domains.hpp"

using namespace htamp::task;

namespace {

template <class D>
HbfResult<typename D::Value> gbfs(const D& d, bool lists, std::uint64_t seed) {
  HbfParams params;
  params.search = SearchControl::DeferredBestFirst;
  params.preferred_list = lists;
  params.type_based_exploration = lists;
  htamp::Rng rng(seed);
  return plan_hbf(d, params, rng, htamp::StopCondition::after_iterations(20000));
}

struct Totals {
  std::size_t solved = 0, valid = 0, expansions = 0;
};

template <class Make>
Totals over_seeds(Make make, bool lists) {
  Totals t;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const auto d = make();
    const auto r = gbfs(d, lists, seed);
    t.solved += r.solved();
    t.expansions += r.stats.expansions;
    if (r.solved()) {
      const auto replay = replay_plan(d, r.plan);
      t.valid += replay.valid && replay.reaches_goal;
    }
  }
  return t;
}

}  // namespace

TEST_CASE("The open lists taking turns shorten the deferred search where it must go back", "[task][hbf][open-lists]") {
  // The gate toy is non-monotonic (the field goes off, then on again behind the robot) and its
  // samplers never run dry: the list of all successors keeps expanding new positions at the top
  // of the plateau (measured: 927 expansions over the ten seeds, 353 with the three lists).
  const auto make = [] { return toy::GateWorld::make(3); };
  const Totals alone = over_seeds(make, false), turns = over_seeds(make, true);
  CHECK(alone.solved == 10);
  CHECK(turns.solved == 10);
  CHECK(turns.valid == 10);
  CHECK(static_cast<double>(turns.expansions) < 0.6 * static_cast<double>(alone.expansions));
}

TEST_CASE("The open lists change nothing where greedy search goes straight", "[task][hbf][open-lists]") {
  // Blocks (a monotonic toy): every expansion already lowers h, the lists find the same plan.
  const auto make = [] { return toy::BlocksWorld::reverse_tower(5); };
  const Totals alone = over_seeds(make, false), turns = over_seeds(make, true);
  CHECK(turns.solved == 10);
  CHECK(turns.valid == 10);
  CHECK(turns.expansions == alone.expansions);
}

TEST_CASE("A plan loses its loops: steps that bring the state back to one it had", "[task][hbf][loops]") {
  // States are integers, a step adds itself: 0 +1 -1 (back at 0) +2 +3 -3 (back at 2) +1.
  const auto add = [](int state, int step) { return state + step; };
  CHECK(loop_free(0, std::vector<int>{1, -1, 2, 3, -3, 1}, add) == std::vector<int>{2, 1});
  // Nested: 0 +1 +2 -2 -1 (back at 1, then at 0) +5.
  CHECK(loop_free(0, std::vector<int>{1, 2, -2, -1, 5}, add) == std::vector<int>{5});
  // A loop that ends where the plan ends: the final state is kept.
  CHECK(loop_free(0, std::vector<int>{4, 1, -1}, add) == std::vector<int>{4});
  // No loop: every step stays.
  CHECK(loop_free(0, std::vector<int>{1, 1, 1}, add) == std::vector<int>{1, 1, 1});
  // A step to a state seen before, after a step away from it: only the loop goes.
  CHECK(loop_free(0, std::vector<int>{3, 1, 1, -2, 7}, add) == std::vector<int>{3, 7});
}
