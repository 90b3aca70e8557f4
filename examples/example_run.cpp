// The run of one composed scenario through the library, shared by the three examples (compiled
// once): validate the scenario, plan (humanoid::plan_scenario), re-check the plan
// (humanoid::validate_plan), write the plan file and its storyboard. See example.hpp.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "example.hpp"
#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/io/plan_file.hpp"
#include "htamp/io/scenario_file.hpp"
#include "htamp/io/svg.hpp"
#include "htamp/robots/bundled.hpp"
#include "instances.hpp"

namespace example {

namespace {

int usage(const char* name) {
  std::fprintf(stderr,
               "usage: %s [--seed N] [--strategy star|rrt|deferred] [--time-limit S] [--out-dir DIR]\n"
               "       %s --check-file SCENARIO.json\n", name, name);
  return 2;
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

template <class Robot>
int plan_and_check(const Robot& robot, const io::Scenario& scenario, const humanoid::PlannerOptions& options,
                   const std::filesystem::path& out_dir) {

  const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(robot, scenario, options);
  std::printf("%s: %s in %.2f s, %zu actions, %zu footsteps (%.1f ms)\n", scenario.name.c_str(),
              out.solved() ? "solved" : ("not solved (" + out.plan.reason + ")").c_str(),
              out.plan.stats.planning_time_s, out.plan.actions.size(), out.plan.footsteps.size(),
              1000.0 * out.plan.stats.footstep_time_s);
  if (!out.solved()) return 1;
  const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(
      robot, scenario, out.plan, {}, backends::FclBackend({backends::FclPairPolicy::FclOnly}));
  std::printf("%s: the validator checked %zu configurations, %zu route poses, %zu footsteps: %s\n",
              scenario.name.c_str(), report.configurations, report.route_poses, report.footsteps,
              report.valid() ? "valid" : "INVALID");
  for (const auto& v : report.violations) std::printf("  %s\n", v.describe().c_str());
  std::filesystem::create_directories(out_dir);
  write_file(out_dir / (scenario.name + ".plan.json"), io::write_plan(out.plan));
  write_file(out_dir / (scenario.name + ".svg"), io::render_svg(scenario, out.plan));
  return report.valid() ? 0 : 1;
}

int run_checked(io::Scenario scenario, int argc, char** argv) {
  const char* name = argv[0];
  humanoid::PlannerOptions options;
  std::filesystem::path out_dir = ".";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) return usage(name);
    const std::string v = argv[++i];
    if (a == "--seed") {
      options.seed = std::strtoull(v.c_str(), nullptr, 10);
    } else if (a == "--time-limit") {
      options.time_limit = std::atof(v.c_str());
      if (!(options.time_limit > 0)) return usage(name);
    } else if (a == "--strategy") {
      if (v == "star") options.strategy = humanoid::RouteStrategy::Star;
      else if (v == "rrt") options.strategy = humanoid::RouteStrategy::Rrt;
      else if (v == "deferred") options.strategy = humanoid::RouteStrategy::Deferred;
      else return usage(name);
    } else if (a == "--out-dir") {
      out_dir = v;
    } else if (a == "--check-file") {
      // The composed scenario and the command line's file describe the same problem.
      const io::Scenario file = io::load_scenario(v);
      scenario.source = file.source;
      if (io::write_scenario(scenario) != io::write_scenario(file)) {
        std::fprintf(stderr, "%s: the composed scenario differs from %s\n", name, v.c_str());
        return 1;
      }
      std::printf("%s: the composed scenario equals %s\n", name, v.c_str());
      return 0;
    } else {
      return usage(name);
    }
  }
  io::validate_scenario(scenario);  // throws io::InputError naming the part that is wrong
  // The robot the scenario names, as its own type: the planner and the validator are templates
  // over the robot and the collision backend (here FCL; the validator sends every pair to FCL).
  const auto robot = instances::load_robot(scenario.robot.model, scenario.robot.model_path);
  return robots::visit(*robot.robot, [&](const auto& r) { return plan_and_check(r, scenario, options, out_dir); });
}

}  // namespace

int run(io::Scenario scenario, int argc, char** argv) {
  try {
    return run_checked(std::move(scenario), argc, argv);
  } catch (const io::InputError& e) {
    std::fprintf(stderr, "%s: %s\n", argv[0], e.what());
    return 2;
  }
}

}  // namespace example
