#pragma once
// Stop conditions: every long-running algorithm takes one and polls it, so a caller can bound it by
// wall time, by iterations, or cancel it from another thread.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <limits>

#include "htamp/core/status.hpp"

namespace htamp {

using Clock = std::chrono::steady_clock;

/// A deadline, an iteration cap and an optional cancel flag, combined.
/// Cheap to copy; `should_stop` is const and safe to call from the planning thread while another
/// thread sets the cancel flag.
class StopCondition {
 public:
  StopCondition() = default;

  static StopCondition after_seconds(double s) {
    StopCondition c;
    c.set_time_limit(s);
    return c;
  }
  static StopCondition after_iterations(std::size_t n) {
    StopCondition c;
    c.max_iterations_ = n;
    return c;
  }

  StopCondition& set_time_limit(double seconds) {
    if (!(seconds < 1e9)) return *this;  // infinity: no deadline (a duration_cast would overflow)
    deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>(seconds));
    has_deadline_ = true;
    return *this;
  }
  StopCondition& set_deadline(Clock::time_point t) {
    deadline_ = t;
    has_deadline_ = true;
    return *this;
  }
  StopCondition& set_max_iterations(std::size_t n) {
    max_iterations_ = n;
    return *this;
  }
  StopCondition& set_cancel_flag(const std::atomic<bool>* flag) {
    cancel_ = flag;
    return *this;
  }

  /// True when the deadline has passed, `iterations` reached the cap, or cancel was requested.
  bool should_stop(std::size_t iterations = 0) const {
    if (iterations >= max_iterations_) return true;
    if (cancel_ && cancel_->load(std::memory_order_relaxed)) return true;
    return has_deadline_ && Clock::now() >= deadline_;
  }
  bool cancelled() const { return cancel_ && cancel_->load(std::memory_order_relaxed); }
  /// The status of a call this condition stopped: Cancelled if the flag is set, else Stopped.
  Status stopped_status() const { return cancelled() ? Status::Cancelled : Status::Stopped; }
  bool has_deadline() const { return has_deadline_; }
  Clock::time_point deadline() const { return deadline_; }
  std::size_t max_iterations() const { return max_iterations_; }
  const std::atomic<bool>* cancel_flag() const { return cancel_; }

  /// The same deadline and cancel flag with its own cap of `n` iterations: a sub-task's budget
  /// counted in its own iterations (the caller's cap counts something else, e.g. expansions).
  /// Budgets in iterations make a seeded run repeat exactly, on any machine.
  StopCondition with_iterations(std::size_t n) const {
    StopCondition c = *this;
    c.max_iterations_ = n;
    return c;
  }

  /// The earlier of this condition and a budget of `seconds` from now (same cap and flag).
  StopCondition with_budget(double seconds) const {
    StopCondition c = *this;
    if (!(seconds < 1e9)) return c;  // an infinite (or absurd) budget adds no deadline
    const auto t = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                      std::chrono::duration<double>(seconds));
    if (!c.has_deadline_ || t < c.deadline_) c.set_deadline(t);
    return c;
  }

 private:
  Clock::time_point deadline_{};
  bool has_deadline_ = false;
  std::size_t max_iterations_ = std::numeric_limits<std::size_t>::max();
  const std::atomic<bool>* cancel_ = nullptr;
};

/// Seconds elapsed since `t0`.
inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace htamp
