#pragma once
// Edge checking at a fixed resolution, in bisection order: alone, or spread over a WorkerTeam.

#include <algorithm>
#include <atomic>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <utility>
#include <vector>

#include "htamp/config.hpp"
#include "htamp/core/workers.hpp"
#include "htamp/planning/concepts.hpp"

namespace htamp::plan {

/// The equal steps n = ceil(d / resolution) of an edge of length d; below 2 (also for NaN) it has
/// no interior states.
inline std::size_t edge_steps(double d, double resolution) {
  const double steps = std::ceil(d / resolution);
  return steps > 1 ? static_cast<std::size_t>(steps) : 1;
}

/// Calls visit(i) for the interior states i / n of an edge of n steps, i in [1, n), in bisection
/// order (strides n/2, n/4, ... coarse to fine: each i has one largest power-of-two divisor, so
/// each is visited once) until visit returns false; then false.
template <class Visit>
bool for_each_in_bisection_order(std::size_t n, Visit&& visit) {
  std::size_t stride = 1;
  while (stride * 2 < n) stride *= 2;  // largest power of two below n
  for (; stride >= 1; stride /= 2)
    for (std::size_t i = stride; i < n; i += 2 * stride)
      if (!visit(i)) return false;
  return true;
}

/// Checks the geodesic a->b at n = ceil(d(a, b) / resolution) equal steps: first b, then the
/// interior states i/n in bisection order (strides n/2, n/4, ... coarse to fine), so an obstacle
/// across the edge is met after a few checks instead of after a sweep from a. Allocation-free.
/// It keeps a scratch state and a counter: one validator per thread.
template <state_space Space, validity_checker<Space> Checker>
class DiscreteMotionValidator {
 public:
  using State = typename Space::State;

  DiscreteMotionValidator(const Space& space, Checker checker, double resolution)
      : space_(&space), checker_(std::move(checker)), resolution_(resolution) {
    HTAMP_CHECK(resolution > 0, "DiscreteMotionValidator: resolution must be positive");
  }

  bool is_valid(const State& s) {
    ++checks_;
    return static_cast<bool>(checker_(s));
  }

  bool check_motion(const State& a, const State& b) {
    if (!is_valid(b)) return false;
    const std::size_t n = edge_steps(space_->distance(a, b), resolution_);
    return for_each_in_bisection_order(n, [&](std::size_t i) {
      space_->interpolate(a, b, static_cast<double>(i) / static_cast<double>(n), scratch_);
      return is_valid(scratch_);
    });
  }

  double resolution() const { return resolution_; }
  std::size_t checks() const { return checks_; }
  void reset_checks() { checks_ = 0; }
  Checker& checker() { return checker_; }
  const Space& space() const { return *space_; }

 private:
  const Space* space_;
  Checker checker_;
  double resolution_;
  std::size_t checks_ = 0;
  State scratch_{};
};

/// A state check that can run on any worker of a team: checker(s, w) is called concurrently for
/// different w (each w on one thread at a time), and its answer depends on s alone, not on w nor on
/// the states checked before, so that an edge's answer is the same for any number of workers.
template <class C, class S>
concept team_validity_checker = state_space<S> && std::predicate<C&, const typename S::State&, std::size_t>;

/// DiscreteMotionValidator's states in its order (b, then by bisection), the first `serial_checks`
/// interior states on the caller, the rest (when at least `min_parallel` remain) interleaved over a
/// WorkerTeam in that same coarse-to-fine order, each worker stopping once any of them finds an
/// invalid state. Where states are cheap to check and most edges are blocked early (routes in a
/// cluttered room) a fork costs more than it saves: those edges end in the serial part.
/// check_motion's answer (every state valid) is the same for any team size; only checks() counts
/// the states that the workers checked past the first invalid one as well.
/// Without a team (or a team of 1) it is DiscreteMotionValidator. Allocates only when an edge is
/// longer than any before (its order buffer). One validator per planner; the team may be shared by
/// the validators of one planner, not used by two planners at once.
template <state_space Space, team_validity_checker<Space> Checker>
class TeamMotionValidator {
 public:
  using State = typename Space::State;

  TeamMotionValidator(const Space& space, Checker checker, double resolution, WorkerTeam* team = nullptr,
                      std::size_t serial_checks = 0, std::size_t min_parallel = 4)
      : space_(&space), checker_(std::move(checker)), resolution_(resolution), serial_checks_(serial_checks),
        min_parallel_(min_parallel) {
    HTAMP_CHECK(resolution > 0, "TeamMotionValidator: resolution must be positive");
    set_team(team);
  }
  /// The team the checks run on (nullptr: the caller alone).
  void set_team(WorkerTeam* team) {
    team_ = team && team->size() > 1 ? team : nullptr;
    scratch_.resize(team_ ? team_->size() : 1);
  }

  bool is_valid(const State& s) {
    ++checks_;
    return static_cast<bool>(checker_(s, std::size_t{0}));
  }

  bool check_motion(const State& a, const State& b) {
    if (!is_valid(b)) return false;
    const std::size_t n = edge_steps(space_->distance(a, b), resolution_);
    order_.clear();
    for_each_in_bisection_order(n, [&](std::size_t i) {
      order_.push_back(i);
      return true;
    });
    const std::size_t m = order_.size(), workers = team_ ? team_->size() : 1;
    const double dn = static_cast<double>(n);
    const std::size_t serial = workers == 1 || m < serial_checks_ + min_parallel_ ? m : serial_checks_;
    for (std::size_t p = 0; p < serial; ++p) {
      ++checks_;
      space_->interpolate(a, b, static_cast<double>(order_[p]) / dn, scratch_[0]);
      if (!checker_(scratch_[0], std::size_t{0})) return false;
    }
    if (serial == m) return true;
    std::atomic<bool> blocked{false};
    std::atomic<std::size_t> checked{0};
    team_->run([&](std::size_t w) {
      std::size_t mine = 0;
      for (std::size_t p = serial + w; p < m; p += workers) {
        if (blocked.load(std::memory_order_relaxed)) break;
        ++mine;
        space_->interpolate(a, b, static_cast<double>(order_[p]) / dn, scratch_[w]);
        if (!checker_(scratch_[w], w)) {
          blocked.store(true, std::memory_order_relaxed);
          break;
        }
      }
      checked.fetch_add(mine, std::memory_order_relaxed);
    });
    checks_ += checked.load(std::memory_order_relaxed);
    return !blocked.load(std::memory_order_relaxed);
  }

  double resolution() const { return resolution_; }
  std::size_t checks() const { return checks_; }
  void reset_checks() { checks_ = 0; }
  Checker& checker() { return checker_; }
  const Space& space() const { return *space_; }
  std::size_t workers() const { return team_ ? team_->size() : 1; }

 private:
  const Space* space_;
  Checker checker_;
  double resolution_;
  WorkerTeam* team_ = nullptr;
  std::size_t serial_checks_, min_parallel_;
  std::size_t checks_ = 0;
  std::vector<State> scratch_;    // one per worker
  std::vector<std::size_t> order_;  // the edge's interior states in checking order
};

}  // namespace htamp::plan
