#pragma once
// Shared plumbing for htamp's benchmark binaries: a Google Benchmark reporter that remembers each
// benchmark's time per iteration, and the `key=value` figure lines every binary ends with.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace htamp::bench {

/// Console output as usual, plus the real time per iteration (ns) of every run, by name.
class RecordingReporter : public benchmark::ConsoleReporter {
 public:
  // No colours: an escape sequence left on the last line would prefix the first key=value figure.
  RecordingReporter() : benchmark::ConsoleReporter(OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Iteration && r.iterations > 0)
        ns_per_iteration_[r.benchmark_name()] = r.GetAdjustedRealTime() *
            benchmark::GetTimeUnitMultiplier(benchmark::kNanosecond) /
            benchmark::GetTimeUnitMultiplier(r.time_unit);
    }
    ConsoleReporter::ReportRuns(runs);
  }
  /// Time per iteration of the benchmark called `name`, in ns; -1 when it did not run.
  double ns(const std::string& name) const {
    const auto it = ns_per_iteration_.find(name);
    return it == ns_per_iteration_.end() ? -1.0 : it->second;
  }

 private:
  std::map<std::string, double> ns_per_iteration_;
};

/// Prints one figure line `key=value`.
inline void figure(const char* key, double value) { std::printf("%s=%.6g\n", key, value); }
inline void figure(const char* key, const std::string& value) {
  std::printf("%s=%s\n", key, value.c_str());
}

/// Runs the registered Google Benchmarks (after the caller removed its own options from argv).
inline RecordingReporter run_registered(int& argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return reporter;
}

/// Median of a sample (by value: sorts a copy).
inline double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
/// The p-th quantile (0..1), nearest rank.
inline double quantile(std::vector<double> v, double p) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  std::size_t k = static_cast<std::size_t>(p * static_cast<double>(v.size()));
  if (k >= v.size()) k = v.size() - 1;
  return v[k];
}

/// The largest value; -1 for an empty sample.
inline double max_of(const std::vector<double>& v) { return v.empty() ? -1.0 : *std::max_element(v.begin(), v.end()); }

/// Median absolute deviation from the median; -1 for an empty sample.
inline double mad(const std::vector<double>& v) {
  if (v.empty()) return -1.0;
  const double m = median(v);
  std::vector<double> dev;
  dev.reserve(v.size());
  for (const double x : v) dev.push_back(std::abs(x - m));
  return median(dev);
}

/// The non-empty parts of a comma-separated list ("a,b,,c" -> a, b, c): option values.
inline std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, ',');)
    if (!part.empty()) out.push_back(part);
  return out;
}

}  // namespace htamp::bench
