// The paper's Fig. 10 for htamp: the three scenarios, each with the three route strategies, over
// N seeds. Per cell: success %, median (MAD) planning time, median plan length, median footstep
// time. Every solved plan is re-checked by the independent validator; an invalid one aborts the
// run (a wrong plan is a defect, not a data point).
//   bench_scenarios [--trials N] [--time-limit S] [--scenarios a,b,..] [--strategies a,b,..]
// Figures: scenario_<name>_<strategy>_{success,median_s,mad_s,plan_length,footsteps_ms}.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/io/scenario_file.hpp"
#include "instances.hpp"
#include "support/report.hpp"

namespace {

using namespace htamp;

humanoid::RouteStrategy strategy_of(const std::string& s) {
  if (s == "rrt") return humanoid::RouteStrategy::Rrt;
  if (s == "deferred") return humanoid::RouteStrategy::Deferred;
  if (s == "star") return humanoid::RouteStrategy::Star;
  std::fprintf(stderr, "bench_scenarios: unknown strategy \"%s\" (star, rrt, deferred)\n", s.c_str());
  std::exit(2);
}

struct Cell {
  std::string scenario, strategy;
  int trials = 0, solved = 0;
  std::vector<double> seconds, length, footsteps_ms;
};

}  // namespace

int main(int argc, char** argv) {
  // The bundled DRC-HUBO; plans re-checked as htamp-validate does (every pair through FCL).
  const drchubo::Robot hubo;
  const backends::FclBackend fcl_only({backends::FclPairPolicy::FclOnly});
  int trials = 20;
  double time_limit = 60.0;
  std::vector<std::string> scenarios{"blocks", "swap", "puzzle"}, strategies{"star", "rrt", "deferred"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--trials" && has_value) trials = std::atoi(argv[++i]);
    else if (a == "--time-limit" && has_value) time_limit = std::atof(argv[++i]);
    else if (a == "--scenarios" && has_value) scenarios = bench::split_list(argv[++i]);
    else if (a == "--strategies" && has_value) strategies = bench::split_list(argv[++i]);
    else {
      std::fprintf(stderr, "usage: bench_scenarios [--trials N] [--time-limit S] [--scenarios a,b] [--strategies a,b]\n");
      return 2;
    }
  }
  if (trials < 1 || !(time_limit > 0)) {
    std::fprintf(stderr, "bench_scenarios: --trials must be >= 1 and --time-limit > 0\n");
    return 2;
  }
  std::vector<Cell> cells;
  for (const std::string& name : scenarios) {
    const io::Scenario sc = io::load_scenario(std::string(HTAMP_SOURCE_DIR) + "/examples/scenarios/" + name + ".json");
    for (const std::string& strategy : strategies) {
      Cell cell;
      cell.scenario = name;
      cell.strategy = strategy;
      for (int seed = 1; seed <= trials; ++seed) {
        humanoid::PlannerOptions o;
        o.strategy = strategy_of(strategy);
        o.seed = static_cast<std::uint64_t>(seed);
        o.time_limit = time_limit;
        const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(hubo, sc, o);
        ++cell.trials;
        std::fprintf(stderr, "  %s %s seed %d: %s, %.2f s\n", name.c_str(), strategy.c_str(), seed,
                     out.solved() ? "solved" : out.plan.reason.c_str(), out.plan.stats.planning_time_s);
        if (!out.solved()) continue;
        const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(hubo, sc, out.plan, {}, fcl_only);
        if (!report.valid()) {
          std::fprintf(stderr, "bench_scenarios: %s %s seed %d: the plan is INVALID (%zu violations)\n", name.c_str(),
                       strategy.c_str(), seed, report.violations.size());
          return 1;
        }
        ++cell.solved;
        cell.seconds.push_back(out.plan.stats.planning_time_s);
        cell.length.push_back(static_cast<double>(out.plan.stats.plan_length));
        cell.footsteps_ms.push_back(1000.0 * out.plan.stats.footstep_time_s);
      }
      const std::string key = "scenario_" + name + "_" + strategy;
      bench::figure((key + "_success").c_str(), 100.0 * cell.solved / cell.trials);
      bench::figure((key + "_median_s").c_str(), bench::median(cell.seconds));
      bench::figure((key + "_mad_s").c_str(), bench::mad(cell.seconds));
      bench::figure((key + "_plan_length").c_str(), bench::median(cell.length));
      bench::figure((key + "_footsteps_ms").c_str(), bench::median(cell.footsteps_ms));
      std::fflush(stdout);
      cells.push_back(std::move(cell));
    }
  }
  // The table, laid out like the paper's Fig. 10 (time limit per run: --time-limit).
  std::printf("\n%-8s %-9s %8s %18s %12s %14s\n", "scenario", "strategy", "success", "time median (MAD)",
              "plan length", "footsteps ms");
  for (const Cell& c : cells) {
    char time[64] = "-", length[32] = "-", steps[32] = "-";
    if (c.solved > 0) {
      std::snprintf(time, sizeof time, "%.2f (%.2f) s", bench::median(c.seconds), bench::mad(c.seconds));
      std::snprintf(length, sizeof length, "%.0f", bench::median(c.length));
      std::snprintf(steps, sizeof steps, "%.1f", bench::median(c.footsteps_ms));
    }
    std::printf("%-8s %-9s %7.0f%% %18s %12s %14s\n", c.scenario.c_str(), c.strategy.c_str(),
                100.0 * c.solved / c.trials, time, length, steps);
  }
  return 0;
}
