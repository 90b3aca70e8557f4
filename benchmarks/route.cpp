// Walking-route planning in the doorway room (docs/planning.md): RRT-connect in SE(2)
// with the 0.6 x 0.8 x 1.8 m walking box, 200 fixed-seed queries, for each collision backend;
// then the star roadmap over 50 queries among 10 configurations; then nearest-neighbour and
// state-check microbenchmarks (Google Benchmark) that back the defaults in docs/planning.md.
//
// Figures (key=value, last lines of the output):
//   route_success, route_median_us, route_p90_us, route_checks_median, route_check_ns
//       the default configuration: FclBackend (default pair policy), linear-scan NN, range
//       0.2 * extent, edge resolution 0.01 * extent = 0.1438 in the SE(2) metric with yaw weight
//       0.5 m/rad (OMPL's SE2 weights and default resolution: the same edge checks as OMPL)
//   route_fcl_median_us, route_fcl_only_median_us, route_primitive_median_us, route_kdtree_median_us
//   star_planner_calls, star_median_us

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/backends/primitive/backend.hpp"
#include "htamp/collision/concepts.hpp"
#include "htamp/core/pose.hpp"
#include "htamp/planning/planning.hpp"
#include "support/report.hpp"

namespace {

using namespace htamp;
using namespace htamp::plan;
namespace col = htamp::collision;

const col::Box walking_box{Vector3(0.6, 0.8, 1.8)};
constexpr double walking_z = 0.9;  // the volume stands on the floor

Isometry3 box_at(double x, double y, double z, double yaw) {
  return Pose2{x, y, yaw}.to_isometry(z);
}

// The doorway room: outer walls, the interior wall with its 1.1 m doorway, two tables.
template <col::collision_backend B>
void build_room(B& b) {
  const double h = 2.5, t = 0.2;
  b.add_object("wall_south", col::Box{Vector3(10 + 2 * t, t, h)}, box_at(5, -t / 2, h / 2, 0));
  b.add_object("wall_north", col::Box{Vector3(10 + 2 * t, t, h)}, box_at(5, 8 + t / 2, h / 2, 0));
  b.add_object("wall_west", col::Box{Vector3(t, 8, h)}, box_at(-t / 2, 4, h / 2, 0));
  b.add_object("wall_east", col::Box{Vector3(t, 8, h)}, box_at(10 + t / 2, 4, h / 2, 0));
  const double d0 = 3.45, d1 = 4.55;
  b.add_object("wall_mid_south", col::Box{Vector3(t, d0, h)}, box_at(5, d0 / 2, h / 2, 0));
  b.add_object("wall_mid_north", col::Box{Vector3(t, 8 - d1, h)},
               box_at(5, (d1 + 8) / 2, h / 2, 0));
  b.add_object("table_1", col::Box{Vector3(1.2, 0.8, 0.75)}, box_at(2.5, 4.2, 0.375, 0));
  b.add_object("table_2", col::Box{Vector3(1.2, 0.8, 0.75)},
               box_at(7.3, 3.6, 0.375, 30.0 * pi / 180.0));
}

// The walking volume at (x, y, yaw) is valid when it hits nothing.
// (The shape variant is built once, and the pose written from one sincos: both showed in perf.)
template <col::collision_backend B>
struct WalkChecker {
  const B* backend;
  col::Shape shape = walking_box;
  bool operator()(const Pose2& p) const {
    Isometry3 T;
    const double c = std::cos(p.yaw), s = std::sin(p.yaw);
    T.linear() << c, -s, 0, s, c, 0, 0, 0, 1;
    T.translation() << p.x, p.y, walking_z;
    T.makeAffine();
    return !backend->shape_hits_world(shape, T);
  }
};

// CPU time of this thread: the machine is shared, so wall time carries other people's load.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

const SE2Space room_space(0, 10, 0, 8, 0.5);
const double resolution = 0.01 * room_space.maximum_extent();  // 0.1438 <= 0.144

struct Query {
  Pose2 from, to;
};

template <class Checker>
std::vector<Query> make_queries(Checker& valid, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Query> qs;
  auto draw = [&](double x0, double x1) {
    for (;;) {
      Pose2 p{uniform(rng, x0, x1), uniform(rng, 0, 8), uniform(rng, -pi, pi)};
      if (valid(p)) return p;
    }
  };
  while (qs.size() < n) {
    const Pose2 a = draw(0, 4.9);
    const Pose2 b = draw(5.1, 10);
    qs.push_back({a, b});
  }
  return qs;
}

struct RouteFigures {
  std::size_t solved = 0, total = 0;
  double median_us = 0, p90_us = 0, cpu_median_us = 0, cpu_p90_us = 0, cpu_mean_us = 0, checks_median = 0, tree_median = 0;
};

template <class NN, col::collision_backend B>
RouteFigures run_routes(const B& backend, const std::vector<Query>& queries) {
  WalkChecker<B> checker{&backend};
  DiscreteMotionValidator validator(room_space, checker, resolution);
  using Planner = RrtConnect<SE2Space, decltype(validator), NN>;
  Planner planner(room_space, validator);
  typename Planner::Data data(room_space);
  typename Planner::Path path;
  std::vector<double> us, cpu, checks, trees;
  RouteFigures f;
  for (std::size_t i = 0; i < queries.size(); ++i) {
    Rng rng(1000 + i);
    const auto stop = StopCondition::after_seconds(5.0);
    const double c0 = thread_cpu_seconds();
    const auto t0 = Clock::now();
    const PlanResult st = planner.solve(queries[i].from, queries[i].to, stop, rng, data, path);
    us.push_back(1e6 * seconds_since(t0));
    cpu.push_back(1e6 * (thread_cpu_seconds() - c0));
    checks.push_back(static_cast<double>(st.state_checks));
    trees.push_back(static_cast<double>(st.start_tree_size + st.goal_tree_size));
    f.solved += st.solved() ? 1 : 0;
  }
  f.total = queries.size();
  f.median_us = bench::median(us);
  f.p90_us = bench::quantile(us, 0.9);
  f.cpu_median_us = bench::median(cpu);
  f.cpu_p90_us = bench::quantile(cpu, 0.9);
  for (double c : cpu) f.cpu_mean_us += c / static_cast<double>(cpu.size());
  f.checks_median = bench::median(checks);
  f.tree_median = bench::median(trees);
  return f;
}

// Mean CPU time of one state check over random states of the room (valid and invalid alike).
template <col::collision_backend B>
double check_ns(const B& backend) {
  WalkChecker<B> checker{&backend};
  Rng rng(77);
  std::vector<Pose2> states(4096);
  for (auto& s : states) room_space.sample_uniform(rng, s);
  std::size_t hits = 0;
  const int rounds = 50;
  const double c0 = thread_cpu_seconds();
  for (int r = 0; r < rounds; ++r)
    for (const auto& s : states) hits += checker(s) ? 1 : 0;
  const double ns = 1e9 * (thread_cpu_seconds() - c0) / (rounds * static_cast<double>(states.size()));
  benchmark::DoNotOptimize(hits);
  return ns;
}

struct StarFigures {
  std::size_t calls = 0, answered = 0;
  double median_us = 0;
};

template <col::collision_backend B>
StarFigures run_star(const B& backend) {
  WalkChecker<B> checker{&backend};
  DiscreteMotionValidator validator(room_space, checker, resolution);
  RrtConnect planner(room_space, validator);
  // 10 collision-free configurations on both sides of the wall; the centre is the first one.
  Rng pick(2016);
  std::vector<Pose2> configs;
  while (configs.size() < 10) {
    Pose2 p;
    room_space.sample_uniform(pick, p);
    if (checker(p)) configs.push_back(p);
  }
  StarRoadmap star(room_space, planner, validator, configs[0]);
  Rng rng(7);
  std::vector<double> us;
  StarFigures f;
  for (int k = 0; k < 50; ++k) {
    const std::size_t i = uniform_index(pick, configs.size());
    std::size_t j = uniform_index(pick, configs.size() - 1);
    if (j >= i) ++j;
    const auto t0 = Clock::now();
    const auto path = star.query(configs[i], configs[j], StopCondition::after_seconds(5.0), rng);
    us.push_back(1e6 * seconds_since(t0));
    f.answered += path ? 1 : 0;
  }
  f.calls = star.stats().planner_calls;
  f.median_us = bench::median(us);
  return f;
}

// --- Google Benchmark microbenchmarks: NN at RRT tree sizes, one state check ---
template <class NN>
void BM_nearest(benchmark::State& state) {
  Rng rng(5);
  NN nn(room_space);
  Pose2 p;
  for (long i = 0; i < state.range(0); ++i) {
    room_space.sample_uniform(rng, p);
    nn.add(p);
  }
  std::vector<Pose2> qs(256);
  for (auto& q : qs) room_space.sample_uniform(rng, q);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(nn.nearest(qs[k++ & 255]));
}
BENCHMARK_TEMPLATE(BM_nearest, LinearNearest<SE2Space>)->RangeMultiplier(4)->Range(16, 4096);
BENCHMARK_TEMPLATE(BM_nearest, KdTreeNearest<SE2Space>)->RangeMultiplier(4)->Range(16, 4096);

// Building a tree of n states and querying once per insert, as RRT does.
template <class NN>
void BM_grow(benchmark::State& state) {
  Rng rng(6);
  std::vector<Pose2> pts(static_cast<std::size_t>(state.range(0)));
  for (auto& q : pts) room_space.sample_uniform(rng, q);
  NN nn(room_space);
  for (auto _ : state) {
    nn.clear();
    nn.add(pts[0]);
    for (std::size_t i = 1; i < pts.size(); ++i) {
      benchmark::DoNotOptimize(nn.nearest(pts[i]));
      nn.add(pts[i]);
    }
  }
}
BENCHMARK_TEMPLATE(BM_grow, LinearNearest<SE2Space>)->RangeMultiplier(4)->Range(16, 4096);
BENCHMARK_TEMPLATE(BM_grow, KdTreeNearest<SE2Space>)->RangeMultiplier(4)->Range(16, 4096);

}  // namespace

int main(int argc, char** argv) {
  // `bench_route --profile`: only the default configuration, repeated, for perf or callgrind.
  if (argc > 1 && std::string(argv[1]) == "--profile") {
    backends::FclBackend fcl;
    build_room(fcl);
    WalkChecker<backends::FclBackend> valid{&fcl};
    const auto queries = make_queries(valid, 200, 20160601);
    double med = 0;
    for (int r = 0; r < 20; ++r) med += run_routes<LinearNearest<SE2Space>>(fcl, queries).cpu_median_us / 20;
    bench::figure("route_cpu_median_us", med);
    return 0;
  }
  bench::run_registered(argc, argv);

  backends::FclBackend fcl;
  backends::FclBackend fcl_only(backends::FclBackendParams{backends::FclPairPolicy::FclOnly});
  backends::PrimitiveBackend prim;
  build_room(fcl);
  build_room(fcl_only);
  build_room(prim);

  WalkChecker<backends::FclBackend> valid{&fcl};
  const auto queries = make_queries(valid, 200, 20160601);

  const RouteFigures def = run_routes<LinearNearest<SE2Space>>(fcl, queries);
  const RouteFigures kd = run_routes<KdTreeNearest<SE2Space>>(fcl, queries);
  const RouteFigures fonly = run_routes<LinearNearest<SE2Space>>(fcl_only, queries);
  const RouteFigures pr = run_routes<LinearNearest<SE2Space>>(prim, queries);
  const StarFigures star = run_star(fcl);

  std::printf("route: resolution %.4f, range %.4f, %zu queries; tree size median %.0f\n",
              resolution, 0.2 * room_space.maximum_extent(), queries.size(), def.tree_median);
  std::printf("route: FclBackend FclOnly %zu/%zu, p90 %.1f us; primitive %zu/%zu; kd-tree %zu/%zu\n",
              fonly.solved, fonly.total, fonly.p90_us, pr.solved, pr.total, kd.solved, kd.total);
  std::printf("star: %zu of 50 answered\n", star.answered);
  bench::figure("route_success", static_cast<double>(def.solved) / static_cast<double>(def.total));
  bench::figure("route_median_us", def.median_us);
  bench::figure("route_p90_us", def.p90_us);
  bench::figure("route_cpu_median_us", def.cpu_median_us);
  bench::figure("route_checks_median", def.checks_median);
  bench::figure("route_check_ns", check_ns(fcl));
  bench::figure("route_fcl_median_us", def.median_us);
  bench::figure("route_fcl_only_median_us", fonly.median_us);
  bench::figure("route_fcl_only_check_ns", check_ns(fcl_only));
  bench::figure("route_primitive_median_us", pr.median_us);
  bench::figure("route_primitive_check_ns", check_ns(prim));
  bench::figure("route_kdtree_median_us", kd.median_us);
  bench::figure("route_kdtree_cpu_median_us", kd.cpu_median_us);
  bench::figure("route_kdtree_cpu_p90_us", kd.cpu_p90_us);
  bench::figure("route_kdtree_cpu_mean_us", kd.cpu_mean_us);
  bench::figure("route_linear_cpu_median_us", def.cpu_median_us);
  bench::figure("route_linear_cpu_p90_us", def.cpu_p90_us);
  bench::figure("route_linear_cpu_mean_us", def.cpu_mean_us);
  bench::figure("star_planner_calls", static_cast<double>(star.calls));
  bench::figure("star_median_us", star.median_us);
  return 0;
}
