// htamp-plan SCENARIO.json [--strategy star|rrt|deferred] [--search ehc|gbfs] [--heuristic ff|rb|ff+rb|add|max] [--seed N]
//                          [--time-limit S] [--optimize S] [--max-detour R] [--elimination-draws D] [--lazy-standing on|off]
//                          [--approach-lift M] [--threads N]
//                          [--seeds SEEDS.json] [--save-seeds SEEDS.json]
//                          [--out PLAN.json] [--svg PLAN.svg] [--html PLAN.html] [--quiet]
// Plans a scenario of the htamp-scenario/1 format with the robot its robot.model names (a bundled
// robot, or a variant of one read from a URDF), shows progress, prints a summary, writes
// the plan (htamp-plan/1), its storyboard and its 3-D replay (--html, docs/viewer.md). --seeds
// replaces the generated grasp seeds of Algorithm 2 with a file of them (htamp-seeds/1);
// --save-seeds writes the seeds in use. --optimize S keeps searching for up to S seconds after the
// first plan for plans that take less time to carry out, and prints each one it finds.
// --max-detour R: each walk at most R times the disc's shortest path between its ends, where such
//   a walk is found (GeometryParams::max_detour, 1.14 by default; 0: the walk of fewest steps).
// --elimination-draws D: how often action elimination draws a motion again (PlannerOptions, -1: off).
// --approach-lift M: a pick's or place's standing trajectory goes through the hand M metres above
//   its target, then straight down (GeometryParams::approach_lift, 0.1 by default; 0: straight).
// --lazy-standing on: a sampled manipulation whose straight standing path is blocked waits for
// the search to apply it before its constrained RRT-connect runs (GeometryParams::lazy_standing,
// off by default). --threads N: the standing trajectories' edge checks on N threads (1 to 64,
// PlannerOptions::threads); the plan is the same for any N. --heuristic: by default h_FF with ehc, and h_FF and red-black
// taking turns with gbfs (humanoid::default_heuristics).
// Exit status: 0 solved, 1 not solved (with the reason), 2 bad input (with the message).

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

#include <unistd.h>

#include "htamp/humanoid/options.hpp"
#include "htamp/io/plan_file.hpp"
#include "htamp/io/replay_html.hpp"
#include "htamp/io/scenario_file.hpp"
#include "htamp/io/svg.hpp"
#include "guarded_main.hpp"
#include "programs.hpp"
#include "three_js.hpp"

namespace {

struct Args {
  std::string scenario, out, svg, html, seeds, save_seeds;
  htamp::humanoid::RouteStrategy strategy = htamp::humanoid::RouteStrategy::Star;
  htamp::task::SearchControl search = htamp::humanoid::PlannerOptions{}.hbf.search;
  htamp::task::HeuristicKind heuristic = htamp::humanoid::PlannerOptions{}.hbf.heuristic;
  std::optional<htamp::task::HeuristicKind> alternate = htamp::humanoid::PlannerOptions{}.hbf.alternate_heuristic;
  bool heuristic_named = false;  // else humanoid::default_heuristics(search)
  std::uint64_t seed = 1;
  double time_limit = 60;
  double optimize = 0;
  double max_detour = htamp::humanoid::GeometryParams{}.max_detour;
  double approach_lift = htamp::humanoid::GeometryParams{}.approach_lift;
  int elimination_draws = htamp::humanoid::PlannerOptions{}.elimination_draws;
  std::size_t threads = 1;
  bool lazy_standing = htamp::humanoid::GeometryParams{}.lazy_standing;
  bool quiet = false;
};

[[noreturn]] void usage_error(const std::string& what) {
  std::fprintf(stderr,
               "htamp-plan: %s\nusage: htamp-plan SCENARIO.json [--strategy star|rrt|deferred] [--search ehc|gbfs] [--heuristic ff|rb|ff+rb|add|max]\n"
               "                  [--seed N] [--time-limit S] [--optimize S] [--max-detour R] [--elimination-draws D]\n"
               "                  [--lazy-standing on|off] [--approach-lift M] [--threads N]\n"
               "                  [--seeds SEEDS.json] [--save-seeds SEEDS.json]\n"
               "                  [--out PLAN.json] [--svg PLAN.svg] [--html PLAN.html] [--quiet]\n",
               what.c_str());
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) usage_error("option " + arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--strategy") {
      const std::string s = value();
      if (s == "star") a.strategy = htamp::humanoid::RouteStrategy::Star;
      else if (s == "rrt") a.strategy = htamp::humanoid::RouteStrategy::Rrt;
      else if (s == "deferred") a.strategy = htamp::humanoid::RouteStrategy::Deferred;
      else usage_error("--strategy must be star, rrt or deferred, not \"" + s + "\"");
    } else if (arg == "--search") {
      const std::string s = value();
      if (s == "ehc") a.search = htamp::task::SearchControl::EnforcedHillClimbing;
      else if (s == "gbfs") a.search = htamp::task::SearchControl::DeferredBestFirst;
      else usage_error("--search must be ehc (enforced hill climbing) or gbfs (deferred greedy best-first), not \"" + s + "\"");
    } else if (arg == "--heuristic") {
      const std::string s = value();
      a.alternate.reset();
      a.heuristic_named = true;
      if (s == "rb") a.heuristic = htamp::task::HeuristicKind::RedBlack;
      else if (s == "ff") a.heuristic = htamp::task::HeuristicKind::FF;
      else if (s == "ff+rb") a.heuristic = htamp::task::HeuristicKind::FF, a.alternate = htamp::task::HeuristicKind::RedBlack;
      else if (s == "add") a.heuristic = htamp::task::HeuristicKind::Add;
      else if (s == "max") a.heuristic = htamp::task::HeuristicKind::Max;
      else usage_error("--heuristic must be ff, rb (red-black), ff+rb (both, taking turns), add or max, not \"" + s + "\"");
    } else if (arg == "--seed") {
      const std::string s = value();
      const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), a.seed);
      if (ec != std::errc() || p != s.data() + s.size()) usage_error("--seed must be a whole number >= 0, not \"" + s + "\"");
    } else if (arg == "--time-limit") {
      const std::string s = value();
      char* end = nullptr;
      a.time_limit = std::strtod(s.c_str(), &end);
      if (end != s.c_str() + s.size() || !std::isfinite(a.time_limit) || a.time_limit <= 0 || a.time_limit > 1e6)
        usage_error("--time-limit must be a number of seconds in (0, 1e6], not \"" + s + "\"");
    } else if (arg == "--optimize") {
      const std::string s = value();
      char* end = nullptr;
      a.optimize = std::strtod(s.c_str(), &end);
      if (end != s.c_str() + s.size() || !std::isfinite(a.optimize) || a.optimize < 0 || a.optimize > 1e6)
        usage_error("--optimize must be a number of seconds in [0, 1e6], not \"" + s + "\"");
    } else if (arg == "--max-detour") {
      const std::string s = value();
      char* end = nullptr;
      a.max_detour = std::strtod(s.c_str(), &end);
      if (end != s.c_str() + s.size() || !(a.max_detour == 0 || (a.max_detour >= 1 && a.max_detour <= 10)))
        usage_error("--max-detour must be 0 (off) or a ratio in [1, 10], not \"" + s + "\"");
    } else if (arg == "--approach-lift") {
      const std::string s = value();
      char* end = nullptr;
      a.approach_lift = std::strtod(s.c_str(), &end);
      if (end != s.c_str() + s.size() || !(a.approach_lift >= 0 && a.approach_lift <= 0.5))
        usage_error("--approach-lift must be a height in [0, 0.5] m, not \"" + s + "\"");
    } else if (arg == "--elimination-draws") {
      const std::string s = value();
      const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), a.elimination_draws);
      if (ec != std::errc() || p != s.data() + s.size() || a.elimination_draws < -1 || a.elimination_draws > 1000)
        usage_error("--elimination-draws must be a whole number in [-1, 1000], not \"" + s + "\"");
    } else if (arg == "--threads") {
      const std::string s = value();
      const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), a.threads);
      if (ec != std::errc() || p != s.data() + s.size() || a.threads < 1 || a.threads > 64)
        usage_error("--threads must be a whole number in [1, 64], not \"" + s + "\"");
    } else if (arg == "--lazy-standing") {
      const std::string s = value();
      if (s != "on" && s != "off") usage_error("--lazy-standing must be on or off, not \"" + s + "\"");
      a.lazy_standing = s == "on";
    } else if (arg == "--out") {
      a.out = value();
    } else if (arg == "--seeds") {
      a.seeds = value();
    } else if (arg == "--save-seeds") {
      a.save_seeds = value();
    } else if (arg == "--svg") {
      a.svg = value();
    } else if (arg == "--html") {
      a.html = value();
    } else if (arg == "--quiet") {
      a.quiet = true;
    } else if (arg == "--help" || arg == "-h") {
      std::printf("usage: htamp-plan SCENARIO.json [--strategy star|rrt|deferred] [--search ehc|gbfs] [--heuristic ff|rb|ff+rb|add|max]\n"
                  "                  [--seed N] [--time-limit S] [--optimize S] [--max-detour R] [--elimination-draws D]\n"
                  "                  [--lazy-standing on|off] [--approach-lift M] [--threads N]\n"
                  "                  [--seeds SEEDS.json] [--save-seeds SEEDS.json]\n"
                  "                  [--out PLAN.json] [--svg PLAN.svg] [--html PLAN.html] [--quiet]\n");
      std::exit(0);
    } else if (!arg.empty() && arg[0] == '-') {
      usage_error("unknown option " + arg);
    } else if (a.scenario.empty()) {
      a.scenario = arg;
    } else {
      usage_error("more than one scenario file given");
    }
  }
  if (a.scenario.empty()) usage_error("no scenario file given");
  if (!a.heuristic_named) {
    const htamp::humanoid::Heuristics h = htamp::humanoid::default_heuristics(a.search);
    a.heuristic = h.heuristic;
    a.alternate = h.alternate;
  }
  return a;
}

// Writes to PATH.tmp then renames, so a failed run never leaves a partial file behind.
void write_file(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw htamp::io::InputError(path, "", "cannot open for writing");
    f << text;
    if (!f) throw htamp::io::InputError(path, "", "write failed");
  }
  std::filesystem::rename(tmp, path);
}

int plan_with(const htamp::instances::RobotHandle& robot, const Args& args, const htamp::io::Scenario& scenario);

}  // namespace

static int run(int argc, char** argv) {
  const Args args = parse(argc, argv);
  htamp::io::Scenario scenario;
  try {
    scenario = htamp::io::load_scenario(args.scenario);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "htamp-plan: %s\n", e.what());
    return 2;
  }
  for (const auto& w : scenario.warnings) std::fprintf(stderr, "htamp-plan: warning: %s\n", w.c_str());

  // The robot (bundled, or the scenario's URDF variant), checked here so that a bad file is bad
  // input, named with its field, before any planning.
  htamp::instances::RobotHandle robot;
  try {
    robot = htamp::instances::load_robot(scenario.robot.model, scenario.robot.model_path);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "htamp-plan: %s: robot.model: %s\n", args.scenario.c_str(), e.what());
    return 2;
  }
  return plan_with(robot, args, scenario);
}

namespace {

// Plans with the loaded robot (the planner, a template over the robot and the backend, is compiled
// in htamp_instances: programs.hpp).
int plan_with(const htamp::instances::RobotHandle& robot, const Args& args, const htamp::io::Scenario& scenario) {
  // The grasp seeds, checked here against the robot so that a bad file is bad input.
  htamp::humanoid::PlannerOptions options;
  const std::string_view hand = htamp::instances::palm_name(robot, scenario.robot.hand);
  try {
    if (!args.seeds.empty()) options.geometry.seeds = htamp::instances::load_seeds_for(robot, args.seeds, hand);
    if (!args.save_seeds.empty())
      write_file(args.save_seeds,
                 htamp::instances::seeds_json(options.geometry.seeds ? *options.geometry.seeds : htamp::instances::seeds(robot)) + "\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "htamp-plan: %s\n", e.what());
    return 2;
  }

  options.strategy = args.strategy;
  options.seed = args.seed;
  options.time_limit = args.time_limit;
  options.optimize = args.optimize;
  options.elimination_draws = args.elimination_draws;
  options.threads = args.threads;
  options.geometry.lazy_standing = args.lazy_standing;
  options.geometry.max_detour = args.max_detour;
  options.geometry.approach_lift = args.approach_lift;
  options.hbf.search = args.search;
  options.hbf.heuristic = args.heuristic;
  options.hbf.alternate_heuristic = args.alternate;
  const bool tty = !args.quiet && isatty(fileno(stderr));
  const auto t0 = htamp::Clock::now();
  if (tty) {
    options.progress_every = 1;
    options.progress = [&, last = -1.0](const htamp::task::HbfProgress& p) mutable {
      const double now = htamp::seconds_since(t0);
      if (now - last < 0.1) return;  // a line ten times a second at most
      last = now;
      std::fprintf(stderr, "\r  %6.2f s  expansions %5zu  samples %5zu  best h %5.1f  open %4zu ",
                   htamp::seconds_since(t0), p.stats.expansions, p.stats.samples_produced, p.stats.best_h, p.open);
    };
  }
  htamp::humanoid::PlanOutcome outcome;
  try {
    outcome = htamp::instances::plan(robot, scenario, options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nhtamp-plan: %s: %s\n", args.scenario.c_str(), e.what());
    return 2;
  }
  if (tty) std::fprintf(stderr, "\n");
  const auto& plan = outcome.plan;
  std::printf("scenario %s, strategy %s, seed %llu: %s\n", scenario.name.c_str(), plan.strategy.c_str(),
              static_cast<unsigned long long>(plan.seed), plan.solved ? "solved" : ("not solved: " + plan.reason).c_str());
  std::printf("  planning %.3f s (search %.3f s), footsteps %.3f s, plan length %llu, expansions %llu, footsteps %zu\n",
              plan.stats.planning_time_s, outcome.search.seconds, plan.stats.footstep_time_s,
              static_cast<unsigned long long>(plan.stats.plan_length),
              static_cast<unsigned long long>(plan.stats.expansions), plan.footsteps.size());
  if (plan.stats.execution_time_s)
    std::printf("  execution %.1f s: walking %.1f s, standing %.1f s\n", *plan.stats.execution_time_s,
                plan.stats.walking_time_s.value_or(0), plan.stats.standing_time_s.value_or(0));
  for (const auto& [kind, n] : plan.stats.samples) std::printf("  samples %-14s %llu\n", kind.c_str(), static_cast<unsigned long long>(n));
  const auto& c = outcome.counters;
  std::printf("  grasp IK %llu calls, %llu failed; approach failures %llu; standing failures %llu; routes %llu, %llu failed\n",
              static_cast<unsigned long long>(c.ik_calls), static_cast<unsigned long long>(c.ik_failures),
              static_cast<unsigned long long>(c.approach_failures), static_cast<unsigned long long>(c.standing_failures),
              static_cast<unsigned long long>(c.route_calls), static_cast<unsigned long long>(c.route_failures));
  if (c.standing_deferred > 0)
    std::printf("  standing trajectories deferred %llu, refined %llu, of those failed %llu; search states dropped %zu\n",
                static_cast<unsigned long long>(c.standing_deferred), static_cast<unsigned long long>(c.standing_refined),
                static_cast<unsigned long long>(c.refine_failures), outcome.search.refined_states_dropped);
  if (args.optimize > 0)
    for (std::size_t k = 0; k < outcome.improvements.size(); ++k) {
      const auto& im = outcome.improvements[k];
      std::printf("  %s at %.2f s: execution %.1f s, plan length %zu\n", k == 0 ? "first plan" : "improved",
                  im.seconds, im.execution_time_s, im.plan_length);
    }
  if (outcome.loop_steps_dropped)
    std::printf("  shortened: %zu steps of the search's plan dropped (stance loops, humanoid/shorten.hpp)\n", outcome.loop_steps_dropped);
  if (outcome.needless_steps_dropped)
    std::printf("  shortened: %zu needless steps dropped (action elimination, humanoid/shorten.hpp)\n", outcome.needless_steps_dropped);
  if (!outcome.loop_steps_dropped && !outcome.needless_steps_dropped && !outcome.shortening_failure.empty())
    std::printf("  not shortened: %s\n", outcome.shortening_failure.c_str());
  if (plan.solved)
    for (std::size_t i = 0; i < plan.actions.size(); ++i)
      std::printf("  %2zu %s\n", i, std::string(htamp::io::action_type(plan.actions[i])).c_str());
  try {
    if (!args.out.empty()) write_file(args.out, htamp::io::write_plan(plan));
    if (!args.svg.empty() && plan.solved) write_file(args.svg, htamp::io::render_svg(scenario, plan));
    if (!args.html.empty() && plan.solved)
      write_file(args.html, htamp::io::render_replay_html(scenario, plan, htamp::instances::viewer_robot(robot),
                                                          htamp::tools::three_js()));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "htamp-plan: %s\n", e.what());
    return 2;
  }
  return plan.solved ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return htamp::tools::guarded_main("htamp-plan", [&] { return run(argc, argv); });
}
