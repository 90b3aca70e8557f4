#include <catch2/catch.hpp>

#include <string>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/humanoid/robot_ref.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/io/scenario_file.hpp"
#include "instances.hpp"
#include "support/drchubo.hpp"

using namespace htamp;

// Action elimination tries dropping presses, and the walk it then joins around them must be
// planned in the world of its state: where the drop leaves a field on across that walk, the drop
// is refused. When such walks were planned only as the plan was built, the build failed
// ("deferred route of action 2 has no path", on 17 of seeds 1-20 here, seed 3 among them) and
// the planner threw away every drop with it (the JVRC-1's seed 3 kept the search's 40 actions
// where the drops that remain give 20).
TEST_CASE("puzzle: a walk that a dropped press leaves blocked refuses that drop, not the shortening",
          "[humanoid][plan]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/puzzle.json");
  humanoid::PlannerOptions options;
  options.seed = 3;
  options.time_limit = 400.0;  // a bound for sanitizer builds, not a figure
  const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(test::drchubo_robot(), sc, options);
  INFO("reason: " << out.plan.reason << "; shortening: " << out.shortening_failure);
  REQUIRE(out.solved());
  CHECK(out.shortening_failure.empty());
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(test::drchubo_robot(), sc, out.plan);
  for (const auto& v : report.violations) UNSCOPED_INFO(v.describe());
  CHECK(report.valid());
}
