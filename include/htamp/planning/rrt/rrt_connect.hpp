#pragma once
// RRT-connect (Kuffner and LaValle, ICRA 2000): two trees, rooted at the start and at the goal,
// take turns to EXTEND toward a random sample and to CONNECT (extend repeatedly) toward the
// other tree's new node. Exact solutions only: the path ends at the goal state itself.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>
#include <vector>

#include "htamp/config.hpp"
#include "htamp/core/random.hpp"
#include "htamp/core/status.hpp"
#include "htamp/core/stop.hpp"
#include "htamp/planning/concepts.hpp"
#include "htamp/planning/nn/linear.hpp"

namespace htamp::plan {

/// Options, fixed for a planner.
struct RrtConnectParams {
  /// Largest step of one EXTEND, in the space's metric. 0 picks 0.2 * maximum_extent(), the
  /// default of OMPL's RRTConnect.
  double range = 0.0;
};

/// What one solve did.
struct PlanResult {
  Status status = Status::Stopped;  ///< Solved, InvalidStart, InvalidGoal, Stopped or Cancelled
  std::size_t iterations = 0;       ///< EXTEND steps toward random samples
  std::size_t state_checks = 0;     ///< validity checks, edges and endpoints included
  std::size_t start_tree_size = 0;  ///< states in the tree rooted at the start
  std::size_t goal_tree_size = 0;   ///< states in the tree rooted at the goal
  double seconds = 0.0;
  bool solved() const { return status == Status::Solved; }
};

/// Mutable buffers of RRT-connect: two trees and scratch states. Reuse one Data across solves:
/// after the first few solves it has the capacity it needs and solving no longer allocates.
template <state_space Space, nearest_neighbors<Space> NN = LinearNearest<Space>>
struct RrtConnectData {
  using State = typename Space::State;
  static constexpr std::uint32_t no_parent = std::numeric_limits<std::uint32_t>::max();

  struct Tree {
    std::vector<State> states;
    std::vector<std::uint32_t> parents;
    NN nn;
    std::size_t size = 0;

    explicit Tree(const Space& space) : nn(space) {}
    void clear() {
      size = 0;
      nn.clear();
    }
    std::uint32_t add(const State& s, std::uint32_t parent) {
      if (size < states.size()) {
        states[size] = s;
        parents[size] = parent;
      } else {
        states.push_back(s);
        parents.push_back(parent);
      }
      nn.add(s);
      return static_cast<std::uint32_t>(size++);
    }
  };

  explicit RrtConnectData(const Space& space) : trees{Tree(space), Tree(space)} {}

  Tree trees[2];  // [0] rooted at the start, [1] at the goal
  State sample{}, step{};
};

/// RRT-connect over a state space and a motion validator (which owns the validity checker).
/// The planner holds references: the space and the validator must outlive it.
template <state_space Space, motion_validator<Space> Validator,
          nearest_neighbors<Space> NN = LinearNearest<Space>>
class RrtConnect {
 public:
  using State = typename Space::State;
  using Path = std::vector<State>;
  using Data = RrtConnectData<Space, NN>;

  RrtConnect(const Space& space, Validator& validator, RrtConnectParams params = {})
      : space_(&space), validator_(&validator), params_(params), data_(space) {
    if (params_.range <= 0) params_.range = 0.2 * space.maximum_extent();
    HTAMP_CHECK(params_.range > 0, "RrtConnect: range must be positive");
  }

  const RrtConnectParams& params() const { return params_; }

  /// Plans from -> to with caller-owned `data`; on success `path` holds from, ..., to.
  PlanResult solve(const State& from, const State& to, const StopCondition& stop, Rng& rng,
                  Data& data, Path& path) {
    const auto t0 = Clock::now();
    const std::size_t checks0 = validator_->checks();
    PlanResult st;
    path.clear();
    auto finish = [&](Status s) {
      st.status = s;
      st.state_checks = validator_->checks() - checks0;
      st.start_tree_size = data.trees[0].size;
      st.goal_tree_size = data.trees[1].size;
      st.seconds = seconds_since(t0);
      return st;
    };
    data.trees[0].clear();
    data.trees[1].clear();
    if (!space_->satisfies_bounds(from) || !validator_->is_valid(from))
      return finish(Status::InvalidStart);
    if (!space_->satisfies_bounds(to) || !validator_->is_valid(to))
      return finish(Status::InvalidGoal);
    data.trees[0].add(from, Data::no_parent);
    data.trees[1].add(to, Data::no_parent);
    if (space_->distance(from, to) == 0) {
      path.push_back(from);
      if (!(from == to)) path.push_back(to);  // e.g. yaw pi and -pi: end on `to` as given
      return finish(Status::Solved);
    }

    std::size_t a = 0;  // the tree that extends toward the sample this iteration
    for (; !should_stop(stop, st.iterations); ++st.iterations, a ^= 1u) {
      auto& ta = data.trees[a];
      auto& tb = data.trees[a ^ 1u];
      space_->sample_uniform(rng, data.sample);
      const auto [ext, ia] = extend(ta, data.sample, data.step);
      if (ext == Step::Trapped) continue;
      // CONNECT: tb grows toward ta's new state until it reaches it or is blocked.
      // After the first step the state just added is the nearest to the target (it is closer
      // by `range` than the previous nearest, requirement 3 of state_space): no search needed.
      auto [con, ib] = extend(tb, ta.states[ia], data.step);
      while (con == Step::Advanced) std::tie(con, ib) = extend_from(tb, ib, ta.states[ia], data.step);
      if (con == Step::Reached) {
        ++st.iterations;
        trace(data, a, ia, ib, path);
        return finish(Status::Solved);
      }
    }
    return finish(stop.stopped_status());
  }

  /// motion_planner: plans with the planner's own Data; statistics in last_result().
  std::optional<Path> plan(const State& from, const State& to, const StopCondition& stop,
                           Rng& rng) {
    Path path;
    last_ = solve(from, to, stop, rng, data_, path);
    if (!last_.solved()) return std::nullopt;
    return path;
  }
  const PlanResult& last_result() const { return last_; }

 private:
  enum class Step { Trapped, Advanced, Reached };

  // The iteration cap and the cancel flag every iteration; the clock every 8th (reading it was 4%
  // of a route solve, and 8 iterations take microseconds).
  static bool should_stop(const StopCondition& stop, std::size_t it) {
    if ((it & 7u) == 0) return stop.should_stop(it);
    return it >= stop.max_iterations() || stop.cancelled();
  }

  // EXTEND: one step of at most `range` from the nearest tree state toward `target`.
  std::pair<Step, std::uint32_t> extend(typename Data::Tree& t, const State& target, State& step) {
    return extend_from(t, static_cast<std::uint32_t>(t.nn.nearest(target)), target, step);
  }
  std::pair<Step, std::uint32_t> extend_from(typename Data::Tree& t, std::uint32_t n,
                                             const State& target, State& step) {
    const double d = space_->distance(t.states[n], target);
    const bool reach = d <= params_.range;
    const State* goal = &target;
    if (!reach) {
      space_->interpolate(t.states[n], target, params_.range / d, step);
      goal = &step;
    }
    if (!validator_->check_motion(t.states[n], *goal)) return {Step::Trapped, 0};
    const std::uint32_t i = t.add(*goal, n);  // copies *goal before any reallocation matters
    return {reach ? Step::Reached : Step::Advanced, i};
  }

  // The path root(start) -> ... -> root(goal) through the meeting states ia (tree a), ib (tree b).
  void trace(const Data& data, std::size_t a, std::uint32_t ia, std::uint32_t ib, Path& path) {
    const auto& ta = data.trees[a];
    const auto& tb = data.trees[a ^ 1u];
    for (std::uint32_t i = ia; i != Data::no_parent; i = ta.parents[i]) path.push_back(ta.states[i]);
    std::reverse(path.begin(), path.end());
    // tb's node ib holds the same state as ta's ia: continue from its parent.
    for (std::uint32_t i = tb.parents[ib]; i != Data::no_parent; i = tb.parents[i])
      path.push_back(tb.states[i]);
    if (a == 1) std::reverse(path.begin(), path.end());
  }

  const Space* space_;
  Validator* validator_;
  RrtConnectParams params_;
  Data data_;
  PlanResult last_;
};

}  // namespace htamp::plan
