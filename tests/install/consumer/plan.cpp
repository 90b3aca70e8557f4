// A downstream planner: plans a scenario file with the bundled DRC-HUBO in the FCL backend and
// checks the plan with the validator, the library's templates instantiated in this unit (the
// tests build it with the system's default compiler, g++ on Debian, while htamp's own builds use
// clang). Usage: consumer_plan SCENARIO.json
#include <cstdio>

#include <htamp/backends/fcl/backend.hpp>
#include <htamp/humanoid/planner.hpp>
#include <htamp/humanoid/validate.hpp>
#include <htamp/io/scenario_file.hpp>
#include <htamp/robots/drchubo/robot.hpp>

int main(int argc, char** argv) {
  using namespace htamp;
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s SCENARIO.json\n", argv[0]);
    return 2;
  }
  const io::Scenario scenario = io::load_scenario(argv[1]);
  const drchubo::Robot robot;
  humanoid::PlannerOptions options;
  options.seed = 1;
  options.time_limit = 60;
  const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(robot, scenario, options);
  if (!out.solved()) {
    std::printf("consumer_plan: %s not solved: %s\n", scenario.name.c_str(), out.plan.reason.c_str());
    return 1;
  }
  const humanoid::ValidationReport report =
      humanoid::validate_plan<backends::FclBackend>(robot, scenario, out.plan);
  std::printf("consumer_plan: %s solved in %.2f s, %zu actions, %s\n", scenario.name.c_str(),
              out.plan.stats.planning_time_s, out.plan.actions.size(), report.valid() ? "valid" : "INVALID");
  return report.valid() ? 0 : 1;
}
