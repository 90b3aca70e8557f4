#pragma once
// What a caller of the planner sets and gets back (humanoid/planner.hpp is the planner): the
// options of the pipeline and of its samplers, the counters and the outcome, apart from the
// templates so that a unit that calls a compiled planner does not compile them.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "htamp/io/plan.hpp"
#include "htamp/task/search.hpp"
#include "htamp/walking/standing_params.hpp"

namespace htamp::ik {
class SeedStore;
}

namespace htamp::humanoid {

/// How walking routes are planned (paper, section V): `Deferred` assumes every route feasible
/// during the search and plans them for the final plan only; `Rrt` calls a new RRT-connect per
/// Move sample; `Star` answers through the multi-query star roadmap centred at the start.
enum class RouteStrategy { Deferred, Rrt, Star };

struct GeometryParams {
  RouteStrategy strategy = RouteStrategy::Star;
  std::size_t samples_per_evaluation = 24;  ///< HBF sampler calls per state evaluation (8 starves the blocks search)
  /// RRT-connect iterations of one route query (the star's edge to a new stance, or a direct
  /// route); a way around enabled fields gets a tenth, a deferred route of the final plan four
  /// times as many. Iterations, not seconds: the same seed gives the same plan on any machine.
  std::size_t route_iterations = 4000;
  /// Random shortcuts of a search route (RouteParams::shortcut_attempts). None (was 25, and 100
  /// before that): a search route keeps its waypoint reduction, which is what decides the fields
  /// it crosses, and the final plan's walks are shortened again in full
  /// (RouteParams::shorten_attempts, reroute). Over puzzle seeds 1-100 the deferred search's
  /// median fell from 1.14 to 0.79 s (docs/humanoid.md, "The heuristic over a flat graph, no
  /// shortcuts in the search's routes").
  std::size_t route_shortcuts = 0;
  /// A star route between two stances is the straight walk where that is free
  /// (RouteParams::star_straight_first): most walks within a room need no edge through the star's
  /// centre, and the search's walks are as short as the final plan's.
  bool route_straight_first = true;
  /// Seeds tried per grasp target (nearest first). 5, not 10: a target the five nearest seeds
  /// miss is rarely reached by the next five, and a new target is cheaper (bench: blocks, swap
  /// and puzzle at 10 seeds each, docs/humanoid.md).
  int grasp_seeds = 5;
  /// The standing trajectories (walk-ready to a grasp or press and back, feet fixed): output
  /// resolution and the budget of the constrained RRT-connect behind a blocked straight path.
  /// 0.09 rad, 18 mm and 0.018 rad of pelvis turn between configurations, under the validator's
  /// 0.1 rad, 20 mm and 0.02 rad: the standing planner is 3/4 of the planning time (perf), and its
  /// cost goes with the resolution.
  walking::StandingParams standing = [] {
    walking::StandingParams p;
    p.max_joint_step = 0.09;
    p.max_pelvis_step = 0.018;
    p.max_pelvis_turn = 0.018;
    // None (was 15, and 40 before that): the RRT-connect's paths, their waypoints reduced, have
    // 3.5 waypoints (4.9 drawn) and shortcuts left them at 4.2, for 2.3 ms a trajectory, as much
    // as the RRT-connect itself (puzzle seed 3, 160 trajectories). Plans are 25 to 38 % faster on
    // blocks and swap, and their standing motions a few seconds longer (docs/humanoid.md).
    p.shortcut_attempts = 0;
    return p;
  }();
  /// A Pick's or Place's standing trajectory drawn after the search (action elimination) whose
  /// straight path is blocked goes through the configuration with the hand this much higher (m),
  /// then straight down (HumanoidGeometry::standing_via_lift); 0: straight to the grasp or the
  /// RRT-connect. The search's own samples do not: through the lift more of them pass, and the
  /// deferred search's tail on the puzzle grew (docs/humanoid.md, Samplers).
  double approach_lift = 0.1;
  double placement_margin = 0.01;          ///< placed footprints keep this inside the table top
  double table_reach = 0.15;               ///< placements within this of a table edge (m)
  /// A grasp fits an object when the robot's heading points in across an edge that is within
  /// table_reach + this of the object (m): the hand reaches a little past the placement band.
  double grasp_edge_slack = 0.15;
  /// A grasp drawn from a region faces within this of an edge's inward normal (rad; the fit
  /// test allows about 0.24). 0: square on, the grasp that reaches furthest across the edge;
  /// measured faster on swap than 0.05 or 0.2 (docs/humanoid.md).
  double grasp_aim = 0.0;
  /// How often a grasp is reused from those already made that fit, rather than drawn anew.
  double grasp_reuse = 0.8;
  /// Whether the robot can face a table edge is probed with the walking volume's front this far
  /// out from the edge (m).
  double edge_probe_clearance = 0.125;
  /// The final plan's walks: an end where the walking volume cannot turn on the spot is also
  /// tried stepped straight back or sideways, at most this far (m), to where it can
  /// (HumanoidGeometry::reroute, RoutePlanner::turning_room).
  double turning_room_reach = 1.0;
  /// The final plan's walks: each at most this many times the shortest path of the disc inscribed
  /// in the walking volume between its ends, where a walk that short is found (HumanoidGeometry::
  /// keep_short); 0: off, the walk of fewest steps as it is. Walking forward takes fewer steps but
  /// may go the long way: stepping back from a table to turn, or round a table's corner rather
  /// than sidestepping past it. 1.14 stays within 1.15 of the benchmarks' disc path (benchmarks/
  /// support/plan_quality.hpp, whose polygons take the rounded corners a little tighter). The
  /// walks it shortens take a few more footsteps, and finding them costs first plans 0 to 12 %
  /// (the README, What it does, measures both robots with it and without).
  double max_detour = 1.14;
  /// A pick's approach and a place's depart may bring the hand links into contact with the object
  /// only while the palm is within this of the grasp (m): the validator's contact reach less 1 cm.
  double contact_reach = 0.09;
  /// HBF's deferred evaluation of standing trajectories (task/domain.hpp requirement 11): a
  /// sampled manipulation whose straight path is blocked is recorded with the constrained
  /// RRT-connect still to run, and it runs only when the search applies the action (most samples
  /// never are). Until then the lazy tests see the straight interpolation, its reach sphere
  /// grown by `pending_reach_margin` so that the action is conditioned on the objects a detour
  /// may touch; a refined motion that may touch another object, or passes a force field the
  /// stand-in does not, is dropped.
  /// Off by default: on, the puzzle plans 20 to 30 % faster, but swap seeds 21, 36 and 38 time
  /// out where every seed of 1-50 solves with it off (docs/humanoid.md, Lazy standing).
  bool lazy_standing = false;
  double pending_reach_margin = 0.25;  ///< [m]
  int refine_attempts = 3;  ///< standing trajectories planned for a pending motion before it is refused
  bool trace = false;                      ///< print each seed's stance, IK, approach and standing outcome to stderr
  /// Grasp seeds for Algorithm 2 in place of the robot's generated ones (io::load_seeds reads
  /// a file of them, io::check_seeds_against checks it fits the model). Null: the robot's.
  std::shared_ptr<const ik::SeedStore> seeds;
};

/// What the samplers did, by kind (the plan file's `stats.samples`).
struct SamplerCounters {
  std::uint64_t pick = 0, place = 0, press = 0, move = 0;
  std::uint64_t ik_calls = 0, ik_failures = 0, approach_failures = 0, standing_failures = 0;
  std::uint64_t route_calls = 0, route_failures = 0;
  /// Lazy standing: manipulations recorded with their trajectory pending, refined by the
  /// search, and of those the ones whose trajectory then failed.
  std::uint64_t standing_deferred = 0, standing_refined = 0, refine_failures = 0;
  std::map<std::string, std::uint64_t> by_kind() const {
    return {{"pick", pick}, {"place", place}, {"press", press}, {"move", move}};
  }
};

struct PlannerOptions {
  RouteStrategy strategy = RouteStrategy::Star;
  std::uint64_t seed = 1;
  double time_limit = 60.0;  ///< seconds, for the whole job (search, deferred routes, footsteps)
  /// Threads that plan (1 to 64): the samplers' standing trajectories check the states of each
  /// long edge of their constrained RRT-connect and of its shortcuts on this many threads
  /// (walking/standing.hpp). Every check's answer depends on its state alone, so the plan is the
  /// same for every thread count (but for its wall-clock fields).
  std::size_t threads = 1;
  /// HBF's search control and successor generation (task/search.hpp); its sampler budget per
  /// evaluation comes from `geometry.samples_per_evaluation`, its progress hook from `progress`.
  /// Enforced hill climbing by default: the paper ran deferred greedy best-first, but in the
  /// puzzle the delete relaxation (a hand both holding and empty) leaves GBFS on a plateau of
  /// ever new sampled states with h < the true next step's, while EHC's breadth-first escape
  /// finds the detour over the middle table (docs/humanoid.md has the figures).
  /// A climb whose round expands `ehc_stall_expansions` states without a better h hands over to
  /// the deferred search with red-black (docs/humanoid.md, Search control: a plateau that new
  /// samples never leave held a puzzle seed to the time limit). The deferred search re-queues a
  /// state that can still sample at h + 0.5 per expansion (HbfParams' 1.0 left the puzzle's p90
  /// at 3.5 s with h_FF and red-black taking turns, 0.5 gives 2.5 s over seeds 1-100). After 1000
  /// expansions without a better value it starts another tree from the initial state beside the
  /// first, over the grown graph, the limit doubled each time (HbfParams::restart_stall_expansions):
  /// puzzle seed 42 sat 6500 expansions on a plateau to the 60 s limit, and solves so; 500
  /// restarted runs that were about to solve, 2000 and 4000 came too late (docs/humanoid.md).
  task::HbfParams hbf = [] {
    task::HbfParams p;
    p.search = task::SearchControl::EnforcedHillClimbing;
    p.ehc_stall_expansions = 2000;
    p.ehc_fallback_heuristic = task::HeuristicKind::RedBlack;
    p.reexpansion_penalty = 0.5;
    p.restart_stall_expansions = 1000;
    return p;
  }();
  const std::atomic<bool>* cancel = nullptr;  ///< set from another thread to stop
  task::HbfProgressCallback progress;         ///< called every `progress_every` expansions
  std::size_t progress_every = 1;
  /// Anytime improvement: seconds to keep improving after the first plan, for plans that take less
  /// time to carry out (0: return the first plan): a quarter searching again under a cost bound,
  /// the rest planning the best task plan's walks again (docs/humanoid.md, Anytime improvement).
  /// Within `time_limit`. The plan then depends on how fast the machine is, not only on the seed.
  double optimize = 0;
  /// Action elimination after the search (drop_needless_actions, humanoid/shorten.hpp): how often
  /// a Pick or Place whose motion meets an object that now stays where it was is drawn again;
  /// 0: only drops that need no new motion; < 0: no action elimination. 64 (docs/humanoid.md,
  /// Needless actions): the blocks scenario's blue_1 is then picked out of its cross of red blocks
  /// on 18 of seeds 1-20 (8 actions), against none with 8 draws.
  int elimination_draws = 64;
  GeometryParams geometry;
};

/// The heuristics a search control runs with when none is named (htamp-plan, the benchmarks):
/// h_FF for enforced hill climbing; for the deferred search h_FF and the red-black value taking
/// turns (HbfParams::alternate_heuristic, task.md). h_FF believes a hand may hold a block and be
/// empty at once, and the deferred search sat on that plateau of the puzzle with h_FF alone; with
/// red-black alone it sat on others, where its value was far below the true distance (the
/// bundled humanoid of the paper, seeds 1-20: h_FF 70 % solved, red-black 100 % with p90 3.6 s,
/// both 100 % with p90 1.6 s; docs/humanoid.md). EHC's breadth-first rounds leave the plateau
/// with either, h_FF a little faster. PlannerOptions::hbf itself keeps HbfParams' default (h_FF
/// alone) whatever the search control.
struct Heuristics {
  task::HeuristicKind heuristic;
  std::optional<task::HeuristicKind> alternate;
};
inline Heuristics default_heuristics(task::SearchControl search) {
  if (search == task::SearchControl::DeferredBestFirst) return {task::HeuristicKind::FF, task::HeuristicKind::RedBlack};
  return {task::HeuristicKind::FF, std::nullopt};
}

/// A plan the planner found on its way: the first, then each one that took less time to carry out.
struct PlanImprovement {
  double seconds = 0;           ///< since planning began
  double execution_time_s = 0;  ///< the plan's execution-time estimate
  std::size_t plan_length = 0;
};

struct PlanOutcome {
  io::Plan plan;
  task::HbfStats search;
  SamplerCounters counters;
  /// Steps of the search's plan that a walk replaced (humanoid/shorten.hpp), 0 when none did or
  /// when the shortened plan was not used; then `shortening_failure` says why, if one was tried.
  std::size_t loop_steps_dropped = 0;
  /// Steps that action elimination dropped (drop_needless_actions), 0 when that plan was not used.
  std::size_t needless_steps_dropped = 0;
  std::string shortening_failure;
  /// The first plan, then each improvement of PlannerOptions::optimize (empty when unsolved).
  std::vector<PlanImprovement> improvements;
  /// The summed wall time of making the samples the returned plan uses (each grasp IK with its
  /// standing trajectory, each route), timed when each was made; planning time over this is the
  /// search overhead. Routes of the deferred strategy, planned after the search, count 0.
  double sample_seconds = 0;
  bool solved() const { return plan.solved; }
};

namespace detail_planner {

inline std::string strategy_name(RouteStrategy s) {
  switch (s) {
    case RouteStrategy::Deferred: return "deferred";
    case RouteStrategy::Rrt: return "rrt";
    case RouteStrategy::Star: return "star";
  }
  return "star";
}

}  // namespace detail_planner

}  // namespace htamp::humanoid
