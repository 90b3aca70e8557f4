// The paper's Fig. 10 for htamp: the three scenarios, each with the three route strategies, over
// N seeds, for each bundled robot asked for (the DRC-HUBO plans examples/scenarios/<name>.json, the
// JVRC-1 <name>_jvrc1.json). Per cell: success %, median (MAD) planning time, median plan length,
// median footstep time. Every solved plan is re-checked by the independent validator; an invalid
// one aborts the run (a wrong plan is a defect, not a data point).
//   bench_scenarios [--robot drchubo,jvrc1] [--trials N] [--time-limit S] [--scenarios a,b,..]
//                   [--strategies a,b,..] [--searches ehc,gbfs[/ff|/rb|/ff+rb]] [--optimize S] [--max-detour R] [--elimination-draws D]
//                   [--lazy-standing on|off] [--threads N,M,..]
// Both search controls by default (enforced hill climbing, the planner's default, and the paper's
// deferred GBFS). A failed run counts in the time median at the time limit, as the paper counts it.
// Figures: scenario_<name>_<strategy>_{success,median_s,mad_s,plan_length,footsteps_ms} for the
// DRC-HUBO with EHC, scenario_<name>_<strategy>_gbfs_... with GBFS, scenario_<robot>_<name>_... for
// another robot. Beside them the plan-quality medians (footsteps, per metre, execution-time
// estimate) and the paper's plan lengths (star). With --optimize S each run keeps improving for S
// seconds (PlannerOptions::optimize): the first plan's execution time is printed beside the one
// returned (..._first_execution_s), and the time to the first plan (..._first_s). The search
// overhead (..._search_overhead): planning time over the summed time of making the samples the
// plan uses (its grasp IK with standing trajectories, its routes), each timed when it was made.
// --threads 1,2 runs every cell with each thread count (PlannerOptions::threads; keys of a count
// other than 1 end in _t<N>) and compares each seed's plan with the first count's, but for the
// wall-clock fields (..._same_plan: the % of solved seeds whose plans are equal; any difference is
// reported on stderr). --max-detour R plans with GeometryParams::max_detour (each walk within R
// times the disc's shortest path where one is found; 1.14 by default, 0: off); a value other than
// the default ends its keys in _detour<100 R>.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/robots/jvrc1/robot.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/io/scenario_file.hpp"
#include "htamp/walking/walking_volume.hpp"
#include "instances.hpp"
#include "support/plan_quality.hpp"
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

/// A search control, optionally with its heuristic after a slash (else humanoid::default_heuristics:
/// h_FF and red-black taking turns for gbfs, h_FF for ehc): ehc, gbfs, gbfs/ff (h_FF alone),
/// gbfs/ff+rb (h_FF and the red-black value taking turns), gbfs/rb (red-black alone).
humanoid::PlannerOptions options_of(const std::string& search) {
  humanoid::PlannerOptions o;
  const std::size_t slash = search.find('/');
  const std::string control = search.substr(0, slash);
  const std::string h = slash == std::string::npos ? "" : search.substr(slash + 1);
  bool ok = true;
  if (control == "gbfs") o.hbf.search = task::SearchControl::DeferredBestFirst;
  else if (control == "ehc") o.hbf.search = task::SearchControl::EnforcedHillClimbing;
  else ok = false;
  if (h == "ff") o.hbf.heuristic = task::HeuristicKind::FF, o.hbf.alternate_heuristic.reset();
  else if (h == "rb") o.hbf.heuristic = task::HeuristicKind::RedBlack, o.hbf.alternate_heuristic.reset();
  else if (h == "ff+rb") o.hbf.heuristic = task::HeuristicKind::FF, o.hbf.alternate_heuristic = task::HeuristicKind::RedBlack;
  else if (h.empty()) {
    const humanoid::Heuristics d = humanoid::default_heuristics(o.hbf.search);
    o.hbf.heuristic = d.heuristic;
    o.hbf.alternate_heuristic = d.alternate;
  }
  else ok = false;
  if (!ok) {
    std::fprintf(stderr, "bench_scenarios: unknown search \"%s\" (ehc or gbfs, optionally /ff, /rb or /ff+rb)\n", search.c_str());
    std::exit(2);
  }
  return o;
}

struct Cell {
  std::string robot, scenario, strategy, search;
  std::size_t threads = 1;
  int compared = 0, same = 0;  // plans compared with the first thread count's, and equal
  int trials = 0, solved = 0;
  std::vector<double> seconds, length, footsteps_ms;
  std::vector<double> footsteps, steps_per_m, execution_s;  // plan quality
  std::vector<double> first_s, first_execution_s;            // the first plan (with --optimize)
  std::vector<double> overhead;  // planning time over the time of making the plan's own samples
  // Walk quality (support/plan_quality.hpp): per plan, footsteps over the footstep bound, and the
  // longest route over each lower bound of its ends (the disc, the body); walking actions right
  // after another, summed.
  std::vector<double> footstep_ratio, disc_ratio, body_ratio;
  int routes = 0, routes_within_disc = 0, routes_within_body = 0;  // over every solved plan's routes
  int walks_after_walks = 0;
};

/// The plan length of the paper's Fig. 10 (star roadmap), for the DRC-HUBO's scenarios.
const char* paper_length(const std::string& robot, const std::string& scenario) {
  if (robot != "drchubo") return "-";
  if (scenario == "blocks") return "24";
  if (scenario == "swap") return "27";
  if (scenario == "puzzle") return "13";
  return "-";
}

struct Settings {
  int trials = 20;
  double time_limit = 60.0;
  std::vector<std::string> scenarios{"blocks", "swap", "puzzle"}, strategies{"star", "rrt", "deferred"};
  std::vector<std::string> searches{"ehc", "gbfs"};
  double optimize = 0;
  int elimination_draws = humanoid::PlannerOptions{}.elimination_draws;
  double max_detour = humanoid::GeometryParams{}.max_detour;
  bool lazy_standing = humanoid::GeometryParams{}.lazy_standing;
  std::vector<std::size_t> threads{1};
};

/// A plan without its wall-clock fields, for comparing the plans of two thread counts.
io::Plan without_clock(io::Plan p) {
  p.stats.planning_time_s = 0;
  p.stats.footstep_time_s = 0;
  return p;
}

/// Runs every cell of `robot`; false when a plan is invalid (the run stops).
template <class Robot>
bool run_robot(const Robot& robot, const Settings& set, std::vector<Cell>& cells) {
  // Plans re-checked as htamp-validate does (every pair through FCL).
  const backends::FclBackend fcl_only({backends::FclPairPolicy::FclOnly});
  const std::string rname(robot.name());
  const std::string suffix = rname == "drchubo" ? "" : "_" + rname;
  // The walking volume's planar box about the base, for the body's route bound.
  const walking::WalkingVolume volume = walking::derive_walking_volume(robot);
  const double centre = volume.body.base_T_shape.translation().x(), depth = volume.body.box.size.x();
  const bench::BodyFootprint body{centre - 0.5 * depth, centre + 0.5 * depth, 0.5 * volume.body.box.size.y()};
  for (const std::string& name : set.scenarios) {
    const io::Scenario sc = io::load_scenario(std::string(HTAMP_SOURCE_DIR) + "/examples/scenarios/" + name + suffix + ".json");
    for (const std::string& strategy : set.strategies)
    for (const std::string& search : set.searches) {
    std::vector<std::optional<io::Plan>> first_plans(static_cast<std::size_t>(set.trials) + 1);  // of threads[0]
    for (const std::size_t threads : set.threads) {
      Cell cell;
      cell.robot = rname;
      cell.scenario = name;
      cell.strategy = strategy;
      cell.search = search;
      cell.threads = threads;
      for (int seed = 1; seed <= set.trials; ++seed) {
        humanoid::PlannerOptions o = options_of(search);
        o.strategy = strategy_of(strategy);
        o.seed = static_cast<std::uint64_t>(seed);
        o.time_limit = set.time_limit;
        o.optimize = set.optimize;
        o.elimination_draws = set.elimination_draws;
        o.geometry.lazy_standing = set.lazy_standing;
        o.geometry.max_detour = set.max_detour;
        o.threads = threads;
        const humanoid::PlanOutcome out = humanoid::plan_scenario<backends::FclBackend>(robot, sc, o);
        ++cell.trials;
        std::fprintf(stderr, "  %s %s %s %s threads %zu seed %d: %s, %.2f s\n", rname.c_str(), name.c_str(), strategy.c_str(),
                     search.c_str(), threads, seed,
                     out.solved() ? "solved" : out.plan.reason.c_str(), out.plan.stats.planning_time_s);
        std::optional<io::Plan>& first = first_plans[static_cast<std::size_t>(seed)];
        if (threads == set.threads.front()) {
          first = without_clock(out.plan);
        } else if (first && (first->solved || out.solved())) {
          ++cell.compared;
          if (*first == without_clock(out.plan)) ++cell.same;
          else std::fprintf(stderr, "    the plan differs from the one with %zu threads\n", set.threads.front());
        }
        if (!out.solved()) {
          // Counted at the limit, as the paper's Fig. 10 counts a failed run.
          cell.seconds.push_back(set.time_limit);
          continue;
        }
        const humanoid::ValidationReport report = humanoid::validate_plan<backends::FclBackend>(robot, sc, out.plan, {}, fcl_only);
        if (!report.valid()) {
          std::fprintf(stderr, "bench_scenarios: %s %s %s %s seed %d: the plan is INVALID (%zu violations)\n", rname.c_str(),
                       name.c_str(), strategy.c_str(), search.c_str(), seed, report.violations.size());
          return false;
        }
        ++cell.solved;
        cell.seconds.push_back(out.plan.stats.planning_time_s);
        cell.length.push_back(static_cast<double>(out.plan.stats.plan_length));
        cell.footsteps_ms.push_back(1000.0 * out.plan.stats.footstep_time_s);
        cell.footsteps.push_back(static_cast<double>(out.plan.footsteps.size()));
        cell.execution_s.push_back(out.plan.stats.execution_time_s.value_or(0));
        const bench::WalkQuality q = bench::walk_quality(sc, out.plan, robot.footstep_params(), body);
        if (q.route_metres > 0) cell.steps_per_m.push_back(q.footsteps / q.route_metres);
        cell.footstep_ratio.push_back(q.footstep_ratio());
        cell.disc_ratio.push_back(q.worst_disc_ratio);
        cell.body_ratio.push_back(q.worst_body_ratio);
        cell.walks_after_walks += q.walks_after_walks;
        cell.routes += q.routes;
        cell.routes_within_disc += q.routes_within_disc;
        cell.routes_within_body += q.routes_within_body;
        std::fprintf(stderr, "    %.0f footsteps, %.2f of the bound; longest route over its lower bounds: disc %.2f, body %.2f\n",
                     q.footsteps, q.footstep_ratio(), q.worst_disc_ratio, q.worst_body_ratio);
        if (out.sample_seconds > 0) cell.overhead.push_back(out.plan.stats.planning_time_s / out.sample_seconds);
        if (!out.improvements.empty()) {
          cell.first_s.push_back(out.improvements.front().seconds);
          cell.first_execution_s.push_back(out.improvements.front().execution_time_s);
        }
      }
      std::string search_key = search;  // key=value names: letters, digits and underscores
      for (char& ch : search_key)
        if (ch == '/' || ch == '+') ch = '_';
      const std::string key = "scenario_" + (suffix.empty() ? "" : rname + "_") + name + "_" + strategy +
                              (search == "ehc" ? "" : "_" + search_key) +
                              (threads == 1 ? "" : "_t" + std::to_string(threads)) +
                              // --max-detour 0: "_detour0", so that its figures keep names of their own
                              (set.max_detour != humanoid::GeometryParams{}.max_detour
                                   ? "_detour" + std::to_string(std::lround(100 * set.max_detour))
                                   : "");
      bench::figure((key + "_success").c_str(), 100.0 * cell.solved / cell.trials);
      bench::figure((key + "_median_s").c_str(), bench::median(cell.seconds));
      bench::figure((key + "_mad_s").c_str(), bench::mad(cell.seconds));
      bench::figure((key + "_p90_s").c_str(), bench::quantile(cell.seconds, 0.9));
      if (cell.compared > 0) bench::figure((key + "_same_plan").c_str(), 100.0 * cell.same / cell.compared);
      bench::figure((key + "_plan_length").c_str(), bench::median(cell.length));
      bench::figure((key + "_footsteps_ms").c_str(), bench::median(cell.footsteps_ms));
      bench::figure((key + "_footsteps").c_str(), bench::median(cell.footsteps));
      bench::figure((key + "_footsteps_per_m").c_str(), bench::median(cell.steps_per_m));
      bench::figure((key + "_execution_s").c_str(), bench::median(cell.execution_s));
      bench::figure((key + "_search_overhead").c_str(), bench::median(cell.overhead));
      bench::figure((key + "_footstep_ratio").c_str(), bench::median(cell.footstep_ratio));
      bench::figure((key + "_footstep_ratio_max").c_str(), bench::max_of(cell.footstep_ratio));
      bench::figure((key + "_route_ratio_max").c_str(), bench::max_of(cell.disc_ratio));
      bench::figure((key + "_route_body_ratio_max").c_str(), bench::max_of(cell.body_ratio));
      bench::figure((key + "_walks_after_walks").c_str(), cell.walks_after_walks);
      if (cell.routes > 0) {
        bench::figure((key + "_routes_within_disc_pct").c_str(), 100.0 * cell.routes_within_disc / cell.routes);
        bench::figure((key + "_routes_within_body_pct").c_str(), 100.0 * cell.routes_within_body / cell.routes);
      }
      if (set.optimize > 0) {
        bench::figure((key + "_first_s").c_str(), bench::median(cell.first_s));
        bench::figure((key + "_first_execution_s").c_str(), bench::median(cell.first_execution_s));
      }
      std::fflush(stdout);
      cells.push_back(std::move(cell));
    }
    }
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  Settings set;
  std::vector<std::string> robots{"drchubo"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--trials" && has_value) set.trials = std::atoi(argv[++i]);
    else if (a == "--time-limit" && has_value) set.time_limit = std::atof(argv[++i]);
    else if (a == "--scenarios" && has_value) set.scenarios = bench::split_list(argv[++i]);
    else if (a == "--strategies" && has_value) set.strategies = bench::split_list(argv[++i]);
    else if (a == "--searches" && has_value) set.searches = bench::split_list(argv[++i]);
    else if (a == "--robot" && has_value) robots = bench::split_list(argv[++i]);
    else if (a == "--optimize" && has_value) set.optimize = std::atof(argv[++i]);
    else if (a == "--max-detour" && has_value) {
      const std::string v = argv[++i];
      char* end = nullptr;
      const double r = std::strtod(v.c_str(), &end);
      if (end != v.c_str() + v.size() || !(r == 0 || (r >= 1 && r <= 10))) {
        std::fprintf(stderr, "bench_scenarios: --max-detour expects 0 or a ratio in [1, 10], got \"%s\"\n", v.c_str());
        return 2;
      }
      set.max_detour = r;
    } else if (a == "--elimination-draws" && has_value) {
      const std::string v = argv[++i];
      char* end = nullptr;
      const long d = std::strtol(v.c_str(), &end, 10);
      if (end == v.c_str() || *end != '\0' || d < -1 || d > 1000) {
        std::fprintf(stderr, "bench_scenarios: --elimination-draws expects a whole number in -1..1000, got \"%s\"\n", v.c_str());
        return 2;
      }
      set.elimination_draws = static_cast<int>(d);
    }
    else if (a == "--threads" && has_value) {
      set.threads.clear();
      for (const std::string& v : bench::split_list(argv[++i])) {
        char* end = nullptr;
        const long n = std::strtol(v.c_str(), &end, 10);
        if (end == v.c_str() || *end != '\0' || n < 1 || n > 64) {
          std::fprintf(stderr, "bench_scenarios: --threads expects whole numbers in 1..64, got \"%s\"\n", v.c_str());
          return 2;
        }
        set.threads.push_back(static_cast<std::size_t>(n));
      }
      if (set.threads.empty()) {
        std::fprintf(stderr, "bench_scenarios: --threads expects at least one count\n");
        return 2;
      }
    }
    else if (a == "--lazy-standing" && has_value && (std::strcmp(argv[i + 1], "on") == 0 || std::strcmp(argv[i + 1], "off") == 0))
      set.lazy_standing = std::strcmp(argv[++i], "on") == 0;
    else {
      std::fprintf(stderr, "usage: bench_scenarios [--robot drchubo,jvrc1] [--trials N] [--time-limit S] [--scenarios a,b] [--strategies a,b] [--searches ehc,gbfs[/ff|/rb|/ff+rb]] [--optimize S] [--max-detour R] [--elimination-draws D] [--lazy-standing on|off] [--threads N,M,..]\n");
      return 2;
    }
  }
  if (set.trials < 1 || !(set.time_limit > 0) || !(set.optimize >= 0)) {
    std::fprintf(stderr, "bench_scenarios: --trials must be >= 1, --time-limit > 0 and --optimize >= 0\n");
    return 2;
  }
  for (const std::string& r : robots)
    if (r != "drchubo" && r != "jvrc1") {
      std::fprintf(stderr, "bench_scenarios: unknown robot \"%s\" (drchubo, jvrc1)\n", r.c_str());
      return 2;
    }
  for (const std::string& s : set.strategies) strategy_of(s);  // refuse a bad name before any run
  for (const std::string& s : set.searches) options_of(s);
  std::vector<Cell> cells;
  for (const std::string& r : robots) {
    const bool ok = r == "drchubo" ? run_robot(instances::bundled_drchubo(), set, cells)
                                   : run_robot(instances::bundled_jvrc1(), set, cells);
    if (!ok) return 1;
  }
  // The table, laid out like the paper's Fig. 10 (time limit per run: --time-limit; a failed run
  // counts in the time median at the limit, as the paper counts it).
  // Plan quality beside it (medians of the solved runs): footsteps, footsteps per metre of route,
  // and the execution-time estimate (stats.execution_time_s).
  std::printf("\ntime: median (MAD) and p90 of every run, a failed run at the limit (%.0f s); the rest: of the solved runs\n",
              set.time_limit);
  std::printf("steps/bound: median (max) over the plans of footsteps over the footstep bound (walking each route segment facing\n"
              "along it, turning on the spot; a passage the walking box fits facing neither way is walked at the heading that\n"
              "fits and costs the fewest steps); route/disc, route/body: the largest route over a lower bound on the shortest\n"
              "route between its ends: the path of the disc inscribed in the plan's walking box, and of the walking body itself\n"
              "turning only where it fits (benchmarks/support/plan_quality.hpp); within %.2f: the share of all the plans'\n"
              "routes that are at most %.2f times each bound (disc / body)\n",
              bench::route_ratio_line, bench::route_ratio_line);
  const bool compare = set.threads.size() > 1;
  std::printf("%-8s %-8s %-9s %-10s %7s %8s %18s %8s %12s %6s %14s %10s %8s %11s %9s", "robot", "scenario", "strategy", "search",
              "threads", "success", "time median (MAD)", "p90", "plan length", "paper", "footsteps ms", "footsteps", "per m",
              "execution", "overhead");
  char within[32];
  std::snprintf(within, sizeof within, "within %.2f", bench::route_ratio_line);
  std::printf(" %13s %10s %10s %13s", "steps/bound", "route/disc", "route/body", within);
  if (set.optimize > 0) std::printf(" %16s %14s", "first plan after", "its execution");
  if (compare) std::printf(" %10s", "same plan");
  std::printf("\n");
  for (const Cell& c : cells) {
    char time[64] = "-", p90[32] = "-", length[32] = "-", steps[32] = "-", nsteps[32] = "-", per_m[32] = "-", exec[32] = "-", over[32] = "-";
    std::snprintf(time, sizeof time, "%.2f (%.2f) s", bench::median(c.seconds), bench::mad(c.seconds));
    std::snprintf(p90, sizeof p90, "%.2f s", bench::quantile(c.seconds, 0.9));
    if (c.solved > 0) {
      std::snprintf(length, sizeof length, "%.0f", bench::median(c.length));
      std::snprintf(steps, sizeof steps, "%.1f", bench::median(c.footsteps_ms));
      std::snprintf(nsteps, sizeof nsteps, "%.0f", bench::median(c.footsteps));
      if (!c.steps_per_m.empty()) std::snprintf(per_m, sizeof per_m, "%.1f", bench::median(c.steps_per_m));
      std::snprintf(exec, sizeof exec, "%.0f s", bench::median(c.execution_s));
      if (!c.overhead.empty()) std::snprintf(over, sizeof over, "%.1f", bench::median(c.overhead));
    }
    std::printf("%-8s %-8s %-9s %-10s %7zu %7.0f%% %18s %8s %12s %6s %14s %10s %8s %11s %9s", c.robot.c_str(),
                c.scenario.c_str(), c.strategy.c_str(), c.search.c_str(), c.threads, 100.0 * c.solved / c.trials, time, p90,
                length, paper_length(c.robot, c.scenario), steps, nsteps, per_m, exec, over);
    if (c.solved > 0)
      std::printf(" %6.2f (%4.2f) %10.2f %10.2f", bench::median(c.footstep_ratio), bench::max_of(c.footstep_ratio),
                  bench::max_of(c.disc_ratio), bench::max_of(c.body_ratio));
    if (c.solved > 0 && c.routes > 0)
      std::printf(" %5.0f / %3.0f %%", 100.0 * c.routes_within_disc / c.routes, 100.0 * c.routes_within_body / c.routes);
    if (set.optimize > 0 && !c.first_s.empty())
      std::printf(" %14.2f s %12.0f s", bench::median(c.first_s), bench::median(c.first_execution_s));
    if (compare && c.compared > 0) std::printf(" %6d/%-3d", c.same, c.compared);
    std::printf("\n");
  }
  return 0;
}
