// Stopping and repeating: the time limit is honoured, a cancel flag set from
// another thread stops the planner, the same seed gives the same plan, and unsolvable scenarios
// end "not solved" with a reason that names what no sample reached.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/io/plan_file.hpp"
#include "htamp/io/scenario_file.hpp"
#include "instances.hpp"
#include "support/drchubo.hpp"

using namespace htamp;

namespace {

io::Scenario example_scenario(const std::string& name) {
  return io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/" + name + ".json");
}
io::Scenario unsolvable_scenario(const std::string& name) {
  return io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/unsolvable/" + name + ".json");
}

// The puzzle with both fields off as well: the wiring keeps exactly one on, which the delete
// relaxation does not see, so the search never ends by itself (however fast it gets) and only the
// limit or the cancel flag stops it.
io::Scenario endless_puzzle() {
  io::Scenario sc = example_scenario("puzzle");
  sc.goal.force_fields = {{"field_far", false}, {"field_near", false}};
  return sc;
}

// Within 10 % of the limit in Release builds. Sanitizer builds run everything 10-20 times slower,
// so an operation that does not poll the stop condition (one relaxed-reachability pass of HBF)
// takes longer there: they check the bound loosely (the point there is that nothing hangs).
#if defined(HTAMP_TEST_SANITIZED)
constexpr double overrun = 2.0, cancel_latency = 1.0;
#else
constexpr double overrun = 1.1, cancel_latency = 0.2;
#endif

// The robot model and its seeds load once per process, outside any one call's budget.
void warm_up() { (void)test::drchubo_robot(); }

humanoid::PlanOutcome run_planner(const io::Scenario& sc, const humanoid::PlannerOptions& o) {
  return humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, o);
}

// The plan file without its two wall-clock figures (the only bytes that may differ run to run).
std::string without_timing(io::Plan p) {
  p.stats.planning_time_s = 0;
  p.stats.footstep_time_s = 0;
  return io::write_plan(p);
}

}  // namespace

TEST_CASE("the time limit is honoured within 10 %", "[humanoid][stopping]") {
  warm_up();
  const io::Scenario sc = endless_puzzle();
  for (const auto strategy : {humanoid::RouteStrategy::Star, humanoid::RouteStrategy::Rrt}) {
    humanoid::PlannerOptions o;
    o.strategy = strategy;
    o.time_limit = 1.0;
    const auto t0 = std::chrono::steady_clock::now();
    const humanoid::PlanOutcome out = run_planner(sc, o);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    INFO("elapsed " << elapsed << " s, reason " << out.plan.reason);
    CHECK_FALSE(out.solved());
    CHECK(out.plan.reason.rfind("timeout", 0) == 0);
    CHECK(elapsed <= overrun * o.time_limit);
  }
}

TEST_CASE("a cancel flag set from another thread stops the planner", "[humanoid][stopping]") {
  warm_up();
  const io::Scenario sc = endless_puzzle();
  std::atomic<bool> cancel{false};
  humanoid::PlannerOptions o;
  o.time_limit = 60.0;
  o.cancel = &cancel;
  const auto t0 = std::chrono::steady_clock::now();
  std::thread canceller([&cancel] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    cancel = true;
  });
  const humanoid::PlanOutcome out = run_planner(sc, o);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  canceller.join();
  INFO("elapsed " << elapsed << " s, reason " << out.plan.reason);
  CHECK_FALSE(out.solved());
  CHECK(out.plan.reason == "cancelled");
  CHECK(elapsed < 0.3 + cancel_latency);
}

TEST_CASE("the same scenario, strategy and seed give the same plan", "[humanoid][stopping]") {
#if defined(HTAMP_TEST_SANITIZED)
  WARN("not under the sanitizers: six whole plans take minutes there (the Release suites run it)");
  return;
#endif
  const io::Scenario sc = example_scenario("swap");
  for (const auto strategy : {humanoid::RouteStrategy::Star, humanoid::RouteStrategy::Rrt}) {
    humanoid::PlannerOptions o;
    o.strategy = strategy;
    o.seed = 4;
    o.time_limit = 400.0;  // a bound for sanitizer builds; Release solves in seconds
    const humanoid::PlanOutcome first = run_planner(sc, o);
    const humanoid::PlanOutcome second = run_planner(sc, o);
    REQUIRE(first.solved());
    CHECK(without_timing(first.plan) == without_timing(second.plan));
    o.seed = 5;  // and the seed matters
    const humanoid::PlanOutcome other = run_planner(sc, o);
    CHECK(without_timing(other.plan) != without_timing(first.plan));
  }
}

TEST_CASE("unsolvable scenarios end not solved, with their reason, within the limit", "[humanoid][stopping]") {
  warm_up();
  struct Case {
    const char* scenario;
    const char* reason;
  };
  for (const Case c : {Case{"walled_table", "no walking route reached a stance at table B"},
                       Case{"high_block", "no grasp of blue_1 was found"}}) {
    humanoid::PlannerOptions o;
    o.time_limit = 3.0;
    const auto t0 = std::chrono::steady_clock::now();
    const humanoid::PlanOutcome out = run_planner(unsolvable_scenario(c.scenario), o);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    INFO(c.scenario << ": elapsed " << elapsed << " s, reason \"" << out.plan.reason << "\"");
    CHECK_FALSE(out.solved());
    CHECK(out.plan.reason.find(c.reason) != std::string::npos);
    CHECK(elapsed <= overrun * o.time_limit);
    // The unsolved plan file is a report: no actions, its reason, parseable.
    const io::Plan reread = io::parse_plan(io::write_plan(out.plan), c.scenario);
    CHECK_FALSE(reread.solved);
    CHECK(reread.reason == out.plan.reason);
  }
}
