#pragma once
// A fixed team of threads for fork-join work inside one planning call (the state checks of one
// edge, planning/motion_validator.hpp). The calling thread is worker 0 and takes part; the others
// spin briefly between jobs, then sleep, because the jobs are short (tens to hundreds of
// microseconds) and come in bursts, so a wake-up through the kernel on every job would eat the gain.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "htamp/config.hpp"

namespace htamp {

/// `threads` workers (the caller and threads - 1 helper threads). run(f) calls f(w) once for each
/// worker w in [0, size()) at the same time, f(0) on the caller, and returns when all have returned.
/// One run at a time: a team belongs to one planner, like its Data. The first exception thrown by
/// any f(w) is rethrown by run. size() == 1 runs f(0) alone and starts no thread.
class WorkerTeam {
  static void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    asm volatile("yield");
#endif
  }

 public:
  explicit WorkerTeam(std::size_t threads = 1) {
    HTAMP_CHECK(threads >= 1 && threads <= 256, "WorkerTeam: threads must be in [1, 256]");
    size_ = threads;
    for (std::size_t w = 1; w < threads; ++w) helpers_.emplace_back([this, w] { serve(w); });
  }
  WorkerTeam(const WorkerTeam&) = delete;
  WorkerTeam& operator=(const WorkerTeam&) = delete;
  ~WorkerTeam() {
    quit_.store(true, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_acq_rel);
    generation_.notify_all();
    for (std::thread& t : helpers_) t.join();
  }

  std::size_t size() const { return size_; }

  template <class F>
  void run(F&& f) {
    if (size_ == 1) {
      f(std::size_t{0});
      return;
    }
    job_ = &f;
    call_ = [](void* job, std::size_t w) { (*static_cast<std::remove_reference_t<F>*>(job))(w); };
    pending_.store(size_ - 1, std::memory_order_relaxed);
    generation_.fetch_add(1, std::memory_order_acq_rel);  // publishes job_ and call_
    generation_.notify_all();
    guarded(0);
    // The helpers' jobs are as short as ours: spin for them rather than sleep or yield (a system
    // call; on virtual machines it can cost more than the job).
    while (pending_.load(std::memory_order_acquire) != 0) cpu_relax();
    if (error_) {
      std::exception_ptr e = std::exchange(error_, nullptr);
      std::rethrow_exception(e);
    }
  }

 private:
  void serve(std::size_t w) {
    std::uint64_t seen = 0;
    for (;;) {
      // Spin a while (jobs come in bursts: the edges of one RRT-connect call), then sleep until
      // the next generation.
      std::uint64_t g = generation_.load(std::memory_order_acquire);
      const auto until = std::chrono::steady_clock::now() + spin_time;
      for (int spin = 1; g == seen; ++spin) {
        if ((spin & 1023) == 0 && std::chrono::steady_clock::now() > until) break;
        cpu_relax();
        g = generation_.load(std::memory_order_acquire);
      }
      while (g == seen) {
        generation_.wait(seen, std::memory_order_acquire);
        g = generation_.load(std::memory_order_acquire);
      }
      seen = g;
      if (quit_.load(std::memory_order_acquire)) return;
      guarded(w);
      pending_.fetch_sub(1, std::memory_order_acq_rel);
    }
  }
  void guarded(std::size_t w) {
    try {
      call_(job_, w);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
    }
  }

  static constexpr std::chrono::microseconds spin_time{2000};
  std::size_t size_ = 1;
  std::vector<std::thread> helpers_;
  std::atomic<std::uint64_t> generation_{0};
  std::atomic<std::size_t> pending_{0};
  std::atomic<bool> quit_{false};
  void* job_ = nullptr;
  void (*call_)(void*, std::size_t) = nullptr;
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

}  // namespace htamp
