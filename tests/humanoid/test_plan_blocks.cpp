#include <catch2/catch.hpp>

#include <variant>

#include <atomic>
#include <cmath>
#include <optional>

#include <nlohmann/json.hpp>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/backends/primitive/backend.hpp"
#include "htamp/constraints/tsr.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/humanoid/robot_ref.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/io/plan_file.hpp"
#include "htamp/io/scenario_file.hpp"
#include "instances.hpp"
#include "support/drchubo.hpp"

using namespace htamp;

// The blocks scenario end to end with a fixed seed: planned with the star roadmap, then re-checked
// by the independent validator (every configuration, route, footstep, the goal).
TEST_CASE("blocks: plan with a fixed seed, and the validator accepts the plan", "[humanoid][plan]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  humanoid::PlannerOptions options;
  options.strategy = humanoid::RouteStrategy::Star;
  options.seed = 1;
  // A bound, not a figure: the search ends when it is solved (about 2 s in Release); sanitizer
  // builds run 10 to 20 times slower and must not fail on the clock.
  options.time_limit = 400.0;
  options.elimination_draws = -1;
  const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, options);
  INFO("reason: " << out.plan.reason);
  REQUIRE(out.solved());
  CHECK(out.plan.stats.plan_length == out.plan.actions.size());
  // blue_1 stands in a cross of red blocks that the search's motions do not get past: some red
  // block is picked and placed before blue_1 is picked. (Action elimination may later draw a
  // motion around the blocks that stay, and drop the move: the red-block test below; it is off
  // here so that the plan is the search's.)
  std::ptrdiff_t first_red_place = -1, blue_1_pick = -1;
  for (std::size_t i = 0; i < out.plan.actions.size(); ++i) {
    if (const auto* pl = std::get_if<io::PlaceAction>(&out.plan.actions[i]);
        pl && pl->object.rfind("red_", 0) == 0 && first_red_place < 0)
      first_red_place = static_cast<std::ptrdiff_t>(i);
    if (const auto* pk = std::get_if<io::PickAction>(&out.plan.actions[i]); pk && pk->object == "blue_1" && blue_1_pick < 0)
      blue_1_pick = static_cast<std::ptrdiff_t>(i);
  }
  CHECK(first_red_place >= 0);
  CHECK(blue_1_pick > first_red_place);
  CHECK(out.counters.standing_deferred == 0);  // lazy standing is off by default
  // A pick sampled while one state was evaluated was proposed again from a later state (the
  // reuse that coupling the standing trajectories to Pick is for, paper section III).
  REQUIRE(out.search.by_template.size() > humanoid::pick_template);
  CHECK(out.search.by_template[humanoid::pick_template].reused > 0);
  // Every grasp is a pose of one of the robot's grasp regions (its TSRs of the block).
  int picks = 0;
  for (const io::Action& a : out.plan.actions) {
    const auto* pk = std::get_if<io::PickAction>(&a);
    if (!pk) continue;
    ++picks;
    Vector3 size = Vector3::Zero();
    for (const io::ObjectSpec& o : sc.objects)
      if (o.name == pk->object) size = o.size;
    const io::PoseArray& g7 = pk->grasp;
    const Isometry3 box_T_palm = isometry_from_xyz_wxyz(g7[0], g7[1], g7[2], g7[3], g7[4], g7[5], g7[6]).inverse();
    bool in_region = false;
    for (const humanoid::GraspRegion& g : test::drchubo_robot().box_grasp_regions(size))
      in_region = in_region || constraints::contains(g.region, box_T_palm, 1e-4);
    INFO("pick " << picks << " of " << pk->object);
    CHECK(in_region);
  }
  CHECK(picks >= 2);
  // Through the file format, as htamp-validate reads it.
  const io::Plan reread = io::parse_plan(io::write_plan(out.plan), "blocks plan");
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(test::drchubo_robot(), sc, reread);
  for (const auto& v : report.violations) UNSCOPED_INFO(v.describe());
  CHECK(report.valid());
}

// The planner is generic over the collision backend: blocks planned with the primitive backend
// (htamp's exact tests only) and with FCL sending every pair to FCL's own narrow phase, each plan
// accepted by the validator in FCL (FclOnly). The counter proves FCL did the planner's tests.
// Lazy standing (HBF's deferred evaluation, GeometryParams::lazy_standing): samples whose straight
// path is blocked wait for the search, most are never planned, and every plan step was (the
// planner checks it); the plan passes the validator.
TEST_CASE("blocks: lazy standing defers blocked standing trajectories, and the plan validates", "[humanoid][plan]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  humanoid::PlannerOptions options;
  options.seed = 1;
  options.time_limit = 400.0;  // a bound for sanitizer builds, not a figure
  options.geometry.lazy_standing = true;
  const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, options);
  INFO("reason: " << out.plan.reason);
  REQUIRE(out.solved());
  CHECK(out.counters.standing_deferred > 0);
  CHECK(out.counters.standing_refined > 0);
  CHECK(out.counters.standing_refined < out.counters.standing_deferred);
  CHECK(out.search.refinements > 0);
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(test::drchubo_robot(), sc, out.plan);
  for (const auto& v : report.violations) UNSCOPED_INFO(v.describe());
  CHECK(report.valid());
}

TEST_CASE("blocks: planned in the primitive backend and in FCL's own narrow phase, both valid",
          "[humanoid][plan][backends]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  const drchubo::Robot& robot = test::drchubo_robot();
  humanoid::PlannerOptions options;
  // Three plans under the sanitizers: a seed whose search is short (17 expands fewest states of
  // seeds 1-20), so that the stage stays within CI's time.
  options.seed = 17;
  options.time_limit = 400.0;  // a bound for sanitizer builds, not a figure
  std::atomic<std::uint64_t> validator_calls{0};
  const backends::FclBackend validator({backends::FclPairPolicy::FclOnly, &validator_calls});

  const humanoid::PlanOutcome primitive = humanoid::plan_scenario<backends::PrimitiveBackend>(robot, sc, options);
  REQUIRE(primitive.solved());
  const humanoid::ValidationReport rp = humanoid::validate_plan<backends::FclBackend>(robot, sc, primitive.plan, {}, validator);
  for (const auto& v : rp.violations) UNSCOPED_INFO(v.describe());
  CHECK(rp.valid());
  CHECK(validator_calls.load() > 1000);  // the validator's pairs went through FCL

  // The same robot through a RobotRef (what the bundled instances plan with) gives the same plan
  // file, but for its timings.
  const humanoid::PlanOutcome via_ref =
      humanoid::plan_scenario<backends::PrimitiveBackend>(humanoid::SphericalRobotRef(robot), sc, options);
  REQUIRE(via_ref.solved());
  auto without_stats = [](const io::Plan& p) {
    nlohmann::json j = nlohmann::json::parse(io::write_plan(p));
    j.erase("stats");
    return j;
  };
  CHECK(without_stats(via_ref.plan) == without_stats(primitive.plan));
  CHECK(via_ref.plan.actions.size() == primitive.plan.actions.size());

  std::atomic<std::uint64_t> planner_calls{0};
  const backends::FclBackend fcl_only({backends::FclPairPolicy::FclOnly, &planner_calls});
  const humanoid::PlanOutcome fcl = humanoid::plan_scenario<backends::FclBackend>(robot, sc, options, fcl_only);
  REQUIRE(fcl.solved());
  CHECK(planner_calls.load() > 10000);  // every route, standing and IK collision test reached FCL
  const humanoid::ValidationReport rf = humanoid::validate_plan<backends::FclBackend>(robot, sc, fcl.plan, {}, validator);
  for (const auto& v : rf.violations) UNSCOPED_INFO(v.describe());
  CHECK(rf.valid());

  // The default policy sends box pairs to htamp's exact tests: FCL is not called for them.
  std::atomic<std::uint64_t> fastest_calls{0};
  const backends::FclBackend fastest({backends::FclPairPolicy::Fastest, &fastest_calls});
  REQUIRE(humanoid::plan_scenario<backends::FclBackend>(robot, sc, options, fastest).solved());
  CHECK(fastest_calls.load() == 0);
}

// Seed 12's search puts a blue block down and picks it up again with the same grasp, only walking in
// between (a loop but for where the robot stands). The planner drops such stretches for one walk
// (humanoid/shorten.hpp): the plan it returns passes the validator and has no stretch that leaves
// the world, the hand and the grasp as they were.
TEST_CASE("blocks: a put-down and pick-up of the same block with the same grasp is dropped", "[humanoid][plan]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  humanoid::PlannerOptions options;
  options.seed = 12;
  options.time_limit = 400.0;  // a bound for sanitizer builds, not a figure
  // The search's sampling of before 2026-12-23 (100 shortcuts a route, 40 a standing trajectory,
  // every standing trajectory planned at once), whose seed 12 makes the loop (1-30 tried); with
  // the search's own budgets (then 25 and 15) no seed of blocks 1-40, swap or puzzle 1-10 did.
  options.geometry.route_shortcuts = 100;
  options.geometry.standing.shortcut_attempts = 40;
  options.geometry.standing.rrt_range = 0.0;  // OMPL's step (before 2026-12-24's 2.0)
  options.geometry.lazy_standing = false;
  options.geometry.route_straight_first = false;  // and star routes through the centre only
  const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, options);
  INFO("reason: " << out.plan.reason << "; shortening: " << out.shortening_failure);
  REQUIRE(out.solved());
  CHECK(out.loop_steps_dropped > 0);
  CHECK(out.shortening_failure.empty());
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(test::drchubo_robot(), sc, out.plan);
  for (const auto& v : report.violations) UNSCOPED_INFO(v.describe());
  CHECK(report.valid());

  const auto near = [](const Pose2& a, const Pose2& b) {
    return std::abs(a.x - b.x) < 1e-9 && std::abs(a.y - b.y) < 1e-9 && std::abs(a.yaw - b.yaw) < 1e-9;
  };
  const std::vector<io::WorldState> states = io::states_along(sc, out.plan);
  // The grasp in the hand before each action and after the last (the replay keeps where the held
  // block sits relative to the base at its pick, which differs by stance for the same grasp).
  std::vector<std::optional<io::PoseArray>> grasp(states.size());
  for (std::size_t i = 0; i < out.plan.actions.size(); ++i) {
    grasp[i + 1] = grasp[i];
    if (const auto* pk = std::get_if<io::PickAction>(&out.plan.actions[i])) grasp[i + 1] = pk->grasp;
    if (std::holds_alternative<io::PlaceAction>(out.plan.actions[i])) grasp[i + 1].reset();
  }
  const auto same_but_robot = [&](std::size_t i, std::size_t j) {
    const io::WorldState& a = states[i];
    const io::WorldState& b = states[j];
    if (a.held != b.held || a.buttons != b.buttons || a.force_fields != b.force_fields) return false;
    if (grasp[i].has_value() != grasp[j].has_value()) return false;
    if (grasp[i])
      for (std::size_t k = 0; k < grasp[i]->size(); ++k)
        if (std::abs((*grasp[i])[k] - (*grasp[j])[k]) > 1e-9) return false;
    for (const auto& [name, pa] : a.objects) {
      if (a.held && name == *a.held) continue;  // carried: its world pose follows the robot
      const io::ObjectPlacement& pb = b.objects.at(name);
      if (pa.on != pb.on || !near(pa.pose, pb.pose) || std::abs(pa.z - pb.z) > 1e-9) return false;
    }
    return true;
  };
  for (std::size_t i = 0; i < states.size(); ++i)
    for (std::size_t j = i + 2; j < states.size(); ++j) {
      bool only_walks = true;
      for (std::size_t k = i; k < j; ++k) only_walks = only_walks && io::route_of(out.plan.actions[k]) != nullptr;
      INFO("actions " << i << " to " << j - 1);
      CHECK((only_walks || !same_but_robot(i, j)));
    }
}

// The paper's search control, deferred greedy best-first search, on blocks. From the start no walk
// reaches a place stance (a walk holding a block starts where it was picked), so the start's
// evaluation leaves the goal relaxed-unreachable; the search must still go on from its successors
// (the picks), or it re-evaluates the start until the time runs out.
TEST_CASE("blocks: deferred greedy best-first search solves it too", "[humanoid][plan][gbfs]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  humanoid::PlannerOptions options;
  options.hbf.search = task::SearchControl::DeferredBestFirst;
  options.seed = 1;
  options.time_limit = 400.0;  // a bound for sanitizer builds, not a figure
  const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, options);
  INFO("reason: " << out.plan.reason);
  REQUIRE(out.solved());
  CHECK(out.search.expansions < 1000);
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(test::drchubo_robot(), sc, out.plan);
  for (const auto& v : report.violations) UNSCOPED_INFO(v.describe());
  CHECK(report.valid());
}

// Seed 4's search moves red blocks that no hand needed out of the way. Action elimination
// (humanoid/shorten.hpp, drop_needless_actions) drops such a move, joins the walks around it and
// replays the rest with every condition tested again, drawing a motion again where one now meets
// the block that stayed (around the blocks that stay, so it may even get past blue_1's cross):
// the plan returned moves fewer red blocks, and passes the validator.
TEST_CASE("blocks: a red block moved to no purpose is dropped from the plan", "[humanoid][plan]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  const auto red_blocks_moved = [](const io::Plan& plan) {
    std::size_t n = 0;
    for (const auto& a : plan.actions)
      if (const auto* pick = std::get_if<io::PickAction>(&a)) n += pick->object.rfind("red", 0) == 0;
    return n;
  };
  humanoid::PlannerOptions options;
  options.seed = 18;  // 2 red blocks moved (seeds 1-17 of the search as it is now move one)
  options.time_limit = 400.0;  // a bound for sanitizer builds, not a figure
  options.elimination_draws = -1;
  const humanoid::PlanOutcome searched = humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, options);
  REQUIRE(searched.solved());
  REQUIRE(red_blocks_moved(searched.plan) > 1);  // what the search found: the case this test is for

  options.elimination_draws = humanoid::PlannerOptions{}.elimination_draws;
  const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, options);
  INFO("reason: " << out.plan.reason << "; shortening: " << out.shortening_failure);
  REQUIRE(out.solved());
  CHECK(out.needless_steps_dropped > 0);
  CHECK(red_blocks_moved(out.plan) < red_blocks_moved(searched.plan));
  CHECK(out.plan.actions.size() < searched.plan.actions.size());
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(test::drchubo_robot(), sc, out.plan);
  for (const auto& v : report.violations) UNSCOPED_INFO(v.describe());
  CHECK(report.valid());
  // No walk follows a walk: the walks around the dropped move became one.
  for (std::size_t i = 1; i < out.plan.actions.size(); ++i)
    CHECK(!(io::route_of(out.plan.actions[i]) && io::route_of(out.plan.actions[i - 1])));
}

// blue_1 stands in a cross of red blocks 3 cm apart. The search moves a red block out of the way;
// action elimination then draws the pick again with the red blocks as obstacles (its standing
// trajectory through the lift, GeometryParams::approach_lift), and with the default draws (64) a
// standing trajectory round them is found: the plan is the fewest actions
// (Move, then per blue block Pick, MoveHolding, Place, with a Move back between). With 8 draws, as
// before, seed 1 kept the red block's four actions (12).
TEST_CASE("blocks: blue_1 is picked out of its cross of red blocks, no red block moved", "[humanoid][plan]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  humanoid::PlannerOptions options;
  options.seed = 1;
  options.time_limit = 400.0;  // a bound for sanitizer builds, not a figure
  const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, options);
  INFO("reason: " << out.plan.reason << "; shortening: " << out.shortening_failure);
  REQUIRE(out.solved());
  for (const auto& a : out.plan.actions)
    if (const auto* pick = std::get_if<io::PickAction>(&a)) CHECK(pick->object.rfind("blue", 0) == 0);
  CHECK(out.plan.actions.size() == 8);
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(test::drchubo_robot(), sc, out.plan);
  for (const auto& v : report.violations) UNSCOPED_INFO(v.describe());
  CHECK(report.valid());
}

// PlannerOptions::threads: the standing planner's edge checks on a team of threads. Every check's
// answer depends on its state alone, so the plan is the one a single thread makes (the JVRC-1 here,
// the DRC-HUBO's puzzle in cli/threads_same_plan); a thread count out of range is refused.
TEST_CASE("blocks: the same plan on 1 and 2 threads (JVRC-1), and 0 threads refused", "[humanoid][plan][threads]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks_jvrc1.json");
  humanoid::PlannerOptions options;
  options.seed = 2;
  options.time_limit = 400.0;  // a bound for sanitizer builds, not a figure
  const auto& robot = instances::bundled_jvrc1();
  std::vector<io::Plan> plans;
  for (std::size_t threads : {std::size_t{1}, std::size_t{2}}) {
    options.threads = threads;
    humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(robot, sc, options);
    INFO("threads " << threads << ", reason: " << out.plan.reason);
    REQUIRE(out.solved());
    out.plan.stats.planning_time_s = out.plan.stats.footstep_time_s = 0;  // the wall-clock fields
    plans.push_back(std::move(out.plan));
  }
  CHECK(plans[0] == plans[1]);
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(robot, sc, plans[1]);
  for (const auto& v : report.violations) UNSCOPED_INFO(v.describe());
  CHECK(report.valid());
  options.threads = 0;
  CHECK_THROWS_WITH(humanoid::plan_scenario<backends::FclBackend>(robot, sc, options),
                    Catch::Contains("PlannerOptions::threads must be in [1, 64], not 0"));
}

// Anytime improvement (PlannerOptions::optimize): the searches under the cost bound, then the walks
// of the best task plan planned again; each plan kept only when it takes less time to carry out,
// and the one returned passes the validator.
TEST_CASE("blocks: --optimize returns a plan no slower to carry out than the first, and valid", "[humanoid][plan][optimize]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  humanoid::PlannerOptions options;
  options.seed = 1;
  options.time_limit = 400.0;  // a bound for sanitizer builds, not a figure
  options.optimize = 3.0;
  const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, options);
  INFO("reason: " << out.plan.reason);
  REQUIRE(out.solved());
  REQUIRE(!out.improvements.empty());
  for (std::size_t i = 1; i < out.improvements.size(); ++i) {
    CHECK(out.improvements[i].execution_time_s < out.improvements[i - 1].execution_time_s);
    CHECK(out.improvements[i].seconds >= out.improvements[i - 1].seconds);
  }
  REQUIRE(out.plan.stats.execution_time_s.has_value());
  CHECK(*out.plan.stats.execution_time_s == out.improvements.back().execution_time_s);
  CHECK(*out.plan.stats.execution_time_s <= out.improvements.front().execution_time_s);
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(test::drchubo_robot(), sc, out.plan);
  for (const auto& v : report.violations) UNSCOPED_INFO(v.describe());
  CHECK(report.valid());
}

// GeometryParams::max_detour: off (0), one of seed 3's walks goes the long way round facing
// forward (1.33 times the disc's path). By default (1.14) every walk is within 1.14 of the disc's
// path between its ends, and the plan still validates.
TEST_CASE("blocks: by default (max_detour 1.14) no walk is longer than 1.14 times the disc's shortest path", "[humanoid][plan]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  const auto& robot = test::drchubo_robot();
  std::vector<io::Rect2> floor;
  for (const auto& o : sc.obstacles) floor.push_back(io::footprint(o));
  for (const auto& t : sc.tables) floor.push_back(io::footprint(t));  // blocks has no fields
  // The disc inscribed in the plan file's walking box (the volume's box, centred on the base).
  const auto longest_detour = [&](const io::Plan& plan) {
    REQUIRE(plan.walking_geometry.box.has_value());
    const double r = 0.5 * std::min((*plan.walking_geometry.box)[0], (*plan.walking_geometry.box)[1]);
    humanoid::DiscDistance disc(sc.room, floor, r);
    double worst = 0;
    for (const io::Action& a : plan.actions)
      if (const std::vector<Pose2>* route = io::route_of(a); route && route->size() >= 2) {
        const double d = disc.shortest(Vector2(route->front().x, route->front().y), Vector2(route->back().x, route->back().y));
        if (std::isfinite(d) && d > 0.05) worst = std::max(worst, walking::planar_length(*route) / d);
      }
    return worst;
  };
  humanoid::PlannerOptions options;
  options.seed = 3;
  options.time_limit = 400.0;  // a bound for sanitizer builds, not a figure
  REQUIRE(options.geometry.max_detour == 1.14);
  options.geometry.max_detour = 0;
  const humanoid::PlanOutcome fewest = humanoid::plan_scenario<backends::FclBackend>(robot, sc, options);
  REQUIRE(fewest.solved());
  CHECK(longest_detour(fewest.plan) > 1.15);  // the long way round, without max_detour
  options.geometry.max_detour = humanoid::GeometryParams{}.max_detour;  // the default
  const humanoid::PlanOutcome kept = humanoid::plan_scenario<backends::FclBackend>(robot, sc, options);
  INFO("reason: " << kept.plan.reason);
  REQUIRE(kept.solved());
  CHECK(longest_detour(kept.plan) <= 1.14 + 1e-9);
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(robot, sc, kept.plan);
  for (const auto& v : report.violations) UNSCOPED_INFO(v.describe());
  CHECK(report.valid());
  options.geometry.max_detour = 0.5;  // neither off nor a ratio
  CHECK_THROWS_WITH(humanoid::plan_scenario<backends::FclBackend>(robot, sc, options),
                    Catch::Contains("GeometryParams::max_detour must be 0 (off) or in [1, 10]"));
}
