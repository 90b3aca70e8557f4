// Planners in parallel threads, each on its own data, do not interfere: every thread computes
// what the same call computes alone. Meant for ThreadSanitizer (scripts/tsan builds and runs this
// folder with -fsanitize=thread), but it is an ordinary test in every build.
//
// Catch2's assertions are not thread-safe: the threads only compute and store their results (or
// the message of what they threw); every check runs in the main thread once they are joined.
#include <catch2/catch.hpp>

#include <cstdint>
#include <exception>
#include <functional>
#include <latch>
#include <string>
#include <thread>
#include <vector>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/io/scenario_file.hpp"
#include "instances.hpp"
#include "htamp/task/task.hpp"
#include "htamp/walking/route_planner.hpp"
#include "htamp/walking/walking_volume.hpp"
#include "support/drchubo.hpp"
#include "task/toy_domains.hpp"

using namespace htamp;

namespace {

/// Runs job(i) for i < n in n threads released together; returns what each returned, in order.
/// A job that throws leaves a default result and its message in errors[i].
template <class R>
std::vector<R> run_in_threads(int n, const std::function<R(int)>& job, std::vector<std::string>& errors) {
  std::vector<R> results(static_cast<std::size_t>(n));
  errors.assign(static_cast<std::size_t>(n), "");
  std::latch start(n);
  std::vector<std::thread> threads;
  for (int i = 0; i < n; ++i)
    threads.emplace_back([&, i] {
      start.arrive_and_wait();  // as much overlap as possible
      try {
        results[static_cast<std::size_t>(i)] = job(i);
      } catch (const std::exception& e) {
        errors[static_cast<std::size_t>(i)] = e.what();
      } catch (...) {
        errors[static_cast<std::size_t>(i)] = "unknown exception";
      }
    });
  for (std::thread& t : threads) t.join();
  return results;
}

void require_no_errors(const std::vector<std::string>& errors) {
  for (std::size_t i = 0; i < errors.size(); ++i) {
    INFO("thread " << i << " threw: " << errors[i]);
    REQUIRE(errors[i].empty());
  }
}

// ---------------------------------------------------------------------------------------------
// HBF on the toy domains

template <class D>
task::HbfResult<typename D::Value> solve_hbf(const D& d, std::uint64_t seed) {
  task::HbfParams params;
  params.search = task::SearchControl::DeferredBestFirst;
  Rng rng(seed);
  return task::plan_hbf(d, params, rng, StopCondition::after_iterations(5000));
}

/// `make()` builds a fresh domain; the sequential run comes first, then `threads` parallel ones.
template <class Make>
void check_hbf_in_parallel(Make make, std::uint64_t seed, int threads) {
  using D = decltype(make());
  using Result = task::HbfResult<typename D::Value>;
  const Result alone = solve_hbf(make(), seed);
  REQUIRE(alone.solved());
  std::vector<std::string> errors;
  const std::vector<Result> par = run_in_threads<Result>(
      threads,
      [&](int) {
        const D d = make();  // this thread's own instance
        return solve_hbf(d, seed);
      },
      errors);
  require_no_errors(errors);
  for (std::size_t i = 0; i < par.size(); ++i) {
    INFO("thread " << i);
    CHECK(par[i].status == alone.status);
    CHECK(par[i].plan == alone.plan);
    CHECK(par[i].plan_names == alone.plan_names);
    CHECK(par[i].states == alone.states);
    CHECK(par[i].stats.expansions == alone.stats.expansions);
    CHECK(par[i].stats.sampler_calls == alone.stats.sampler_calls);
  }
}

// ---------------------------------------------------------------------------------------------
// Routes with the FCL backend

Isometry3 at(double x, double y, double z, double yaw = 0) { return Pose2{x, y, yaw}.to_isometry(z); }

/// An 8 x 5 m room: two tables, a crate in the middle and a barrel (a cylinder: FCL's GJK path).
void furnish(backends::FclBackend& b) {
  b.add_object("table_a", collision::Box{Vector3(1.2, 0.8, 0.75)}, at(2.0, 0.8, 0.375));
  b.add_object("table_b", collision::Box{Vector3(1.2, 0.8, 0.75)}, at(6.0, 4.0, 0.375, 0.4));
  b.add_object("crate", collision::Box{Vector3(0.8, 1.6, 1.0)}, at(4.0, 2.5, 0.5));
  b.add_object("barrel", collision::Cylinder{0.3, 1.0}, at(5.5, 1.2, 0.5));
}
const walking::RoomBounds room{0, 8, 0, 5};

struct Routes {
  std::vector<Status> status;
  std::vector<std::vector<Pose2>> routes;
};

/// One direct route across the crate's row, then star routes between three goals.
Routes plan_routes(const backends::FclBackend& b, const walking::WalkingVolume& v, std::uint64_t seed) {
  walking::RoutePlanner<backends::FclBackend> planner(b, v, room);
  Rng rng(seed);
  Routes out;
  std::vector<Pose2> route;
  const Pose2 centre{1.0, 2.5, 0.0};
  const auto keep = [&](const walking::RouteResult& r) {
    out.status.push_back(r.status);
    out.routes.push_back(route);
  };
  keep(planner.plan(centre, {7.0, 2.0, 1.5}, StopCondition::after_iterations(20000), rng, route));
  const std::vector<Pose2> goals{{7.0, 2.0, 1.5}, {6.5, 0.7, -0.5}, {2.5, 4.2, 3.0}};
  for (std::size_t i = 0; i < goals.size(); ++i)
    for (std::size_t j = 0; j < goals.size(); ++j)
      if (i != j)
        keep(planner.plan_via_star(centre, goals[i], goals[j], StopCondition::after_iterations(20000), rng, route));
  return out;
}

void check_routes_equal(const std::vector<Routes>& par, const Routes& alone) {
  for (std::size_t i = 0; i < par.size(); ++i) {
    INFO("thread " << i);
    CHECK(par[i].status == alone.status);
    CHECK(par[i].routes == alone.routes);
  }
}

}  // namespace

TEST_CASE("HBF in 4 threads, each on its own toy domain, plans what it plans alone", "[parallel][task]") {
  SECTION("blocks world (finite samplers)") {
    check_hbf_in_parallel([] { return toy::BlocksWorld::reverse_tower(4); }, 42, 4);
  }
  SECTION("line world (continuous samplers)") {
    check_hbf_in_parallel([] { return toy::LineWorld::pick_place(3); }, 42, 4);
  }
  SECTION("gate world (non-monotonic)") {
    check_hbf_in_parallel([] { return toy::GateWorld::make(2); }, 7, 4);
  }
}

TEST_CASE("route planners with the FCL backend in 3 threads plan the same routes as alone", "[parallel][walking]") {
  const std::uint64_t seed = 7;
  const walking::WalkingVolume volume = walking::derive_walking_volume(drchubo::Robot{});
  backends::FclBackend shared;
  furnish(shared);
  const Routes alone = plan_routes(shared, volume, seed);
  REQUIRE(alone.status.size() == 7);
  for (std::size_t k = 0; k < alone.status.size(); ++k) {
    INFO("route " << k);
    REQUIRE(alone.status[k] == Status::Solved);
    CHECK(alone.routes[k].size() >= 2);
  }

  SECTION("each thread loads the robot (URDF) and builds its own backend, world and planner") {
    std::vector<std::string> errors;
    const auto par = run_in_threads<Routes>(
        3,
        [&](int) {
          const walking::WalkingVolume v = walking::derive_walking_volume(drchubo::Robot{});
          backends::FclBackend b;
          furnish(b);
          return plan_routes(b, v, seed);
        },
        errors);
    require_no_errors(errors);
    check_routes_equal(par, alone);
  }
  SECTION("one const backend shared by the threads, a planner each (the backend's documented guarantee)") {
    std::vector<std::string> errors;
    const backends::FclBackend& b = shared;
    const auto par = run_in_threads<Routes>(3, [&](int) { return plan_routes(b, volume, seed); }, errors);
    require_no_errors(errors);
    check_routes_equal(par, alone);
  }
}

// The whole humanoid planner, each thread with its own copy of the scenario. Its route budgets are
// wall-clock for now, so outcomes under load may differ: only "both solved or both not" is compared.
// Hidden from the ordinary suites (test_plan_blocks plans blocks already); scripts/tsan runs it
// (about 10 s under ThreadSanitizer on 2 cores), or run test_parallel "[parallel-humanoid]".
TEST_CASE("the humanoid planner in 2 threads on copies of the blocks scenario", "[.][parallel-humanoid]") {
  const io::Scenario sc =
      io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  struct Outcome {
    bool solved = false;
    std::string reason;
  };
  std::vector<std::string> errors;
  const auto par = run_in_threads<Outcome>(
      2,
      [&](int) {
        const io::Scenario mine = sc;  // this thread's own copy
        humanoid::PlannerOptions options;
        options.seed = 17;  // the shortest blocks search of seeds 1-20 (as the backends test)
        options.time_limit = 120.0;
        // One const robot shared by both planners (its documented guarantee).
        const humanoid::PlanOutcome out =
            humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), mine, options);
        return Outcome{out.solved(), out.plan.reason};
      },
      errors);
  require_no_errors(errors);
  INFO("reasons: '" << par[0].reason << "', '" << par[1].reason << "'");
  CHECK(par[0].solved == par[1].solved);
}

// The threaded planner (PlannerOptions::threads = 2: the standing planner's edge checks on a
// WorkerTeam): what ThreadSanitizer is to see is the team's hand-over and the helpers' own
// projectors next to the shared robot and backend. The plan must be the one thread's plan.
// Hidden like the case above; scripts/tsan runs it.
TEST_CASE("the humanoid planner on a team of 2 threads plans what it plans on one", "[.][parallel-humanoid]") {
  const io::Scenario sc =
      io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  humanoid::PlannerOptions options;
  options.seed = 17;
  options.time_limit = 120.0;
  std::vector<io::Plan> plans;
  for (std::size_t threads : {std::size_t{1}, std::size_t{2}}) {
    options.threads = threads;
    humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, options);
    INFO("threads " << threads << ", reason: " << out.plan.reason);
    REQUIRE(out.solved());
    out.plan.stats.planning_time_s = out.plan.stats.footstep_time_s = 0;  // the wall-clock fields
    plans.push_back(std::move(out.plan));
  }
  CHECK(plans[0] == plans[1]);
}
