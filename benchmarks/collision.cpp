// bench_collision: one walking-volume state check (the 0.6 x 0.8 x 1.8 m box) in the doorway room
// (docs/collision.md), per backend, on free and on overlapping poses; plus the box-box
// pair tests alone (FCL's boxBox2 vs the separating-axis test) and the OMPL-style FCL setup
// (collision objects in a dynamic AABB tree) as the same-machine reference.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <vector>

#include "htamp/backends/fcl/backend.hpp"
#include "support/fcl_reference_world.hpp"
#include "htamp/backends/primitive/backend.hpp"
#include "htamp/core/angles.hpp"
#include "htamp/core/random.hpp"
#include "support/report.hpp"

using namespace htamp;
using namespace htamp::collision;

namespace {

const Box kWalkingVolume{Vector3(0.6, 0.8, 1.8)};

Isometry3 at(double x, double y, double z, double yaw = 0.0) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix();
  T.translation() = Vector3(x, y, z);
  return T;
}

struct RoomBox {
  Box box;
  Isometry3 pose;
};

/// The doorway room: outer walls 0.2 m thick (2 m high), the interior wall at x = 5 with the
/// doorway y in [3.45, 4.55], two 1.2 x 0.8 x 0.75 m tables.
std::vector<RoomBox> doorway_room() {
  const double t = 0.2, h = 2.0;
  return {
      {Box{Vector3(10 + 2 * t, t, h)}, at(5, -t / 2, h / 2)},      // south
      {Box{Vector3(10 + 2 * t, t, h)}, at(5, 8 + t / 2, h / 2)},   // north
      {Box{Vector3(t, 8, h)}, at(-t / 2, 4, h / 2)},               // west
      {Box{Vector3(t, 8, h)}, at(10 + t / 2, 4, h / 2)},           // east
      {Box{Vector3(t, 3.45, h)}, at(5, 3.45 / 2, h / 2)},          // interior, below the door
      {Box{Vector3(t, 8 - 4.55, h)}, at(5, (4.55 + 8) / 2, h / 2)},  // interior, above the door
      {Box{Vector3(1.2, 0.8, 0.75)}, at(2.5, 4.2, 0.375)},
      {Box{Vector3(1.2, 0.8, 0.75)}, at(7.3, 3.6, 0.375, pi / 6)},
  };
}

template <class B>
B make_backend(B b) {
  const char* names[] = {"south", "north", "west", "east", "door_low", "door_high", "table_a",
                         "table_b"};
  int i = 0;
  for (const RoomBox& r : doorway_room()) b.add_object(names[i++], r.box, r.pose);
  return b;
}

struct Poses {
  std::vector<Isometry3> free, overlapping;
};

/// 1024 free and 1024 overlapping walking-volume poses, uniform over the room (fixed seed).
Poses sample_poses() {
  const backends::PrimitiveBackend judge = make_backend(backends::PrimitiveBackend{});
  Rng rng(4);
  Poses p;
  while (p.free.size() < 1024 || p.overlapping.size() < 1024) {
    const Isometry3 T = at(uniform(rng, 0, 10), uniform(rng, 0, 8), 0.9, uniform(rng, -pi, pi));
    auto& bin = judge.shape_hits_world(kWalkingVolume, T) ? p.overlapping : p.free;
    if (bin.size() < 1024) bin.push_back(T);
  }
  return p;
}

template <class B>
void register_check(const char* name, const B& backend, const std::vector<Isometry3>& poses,
                    bool expect) {
  benchmark::RegisterBenchmark(name, [&backend, &poses, expect](benchmark::State& st) {
    std::size_t i = 0, wrong = 0;
    for (auto _ : st) {
      const bool hit = backend.shape_hits_world(kWalkingVolume, poses[i]);
      benchmark::DoNotOptimize(hit);
      wrong += hit != expect;
      i = (i + 1) & 1023;
    }
    if (wrong) st.SkipWithError("backend disagrees with the primitive judge");
  });
}

}  // namespace

int main(int argc, char** argv) {
  const Poses poses = sample_poses();
  const auto primitive = make_backend(backends::PrimitiveBackend{});
  const auto fcl = make_backend(backends::FclBackend{});
  const auto fcl_only =
      make_backend(backends::FclBackend(backends::FclBackendParams{backends::FclPairPolicy::FclOnly}));
  backends::FclReferenceWorld reference;
  for (const RoomBox& r : doorway_room()) reference.add_box(r.box, r.pose);
  auto query = backends::FclReferenceWorld::make_query(kWalkingVolume);

  register_check("check_primitive", primitive, poses.free, false);
  register_check("check_primitive_overlap", primitive, poses.overlapping, true);
  register_check("check_fcl", fcl, poses.free, false);
  register_check("check_fcl_overlap", fcl, poses.overlapping, true);
  register_check("check_fcl_only", fcl_only, poses.free, false);
  register_check("check_fcl_only_overlap", fcl_only, poses.overlapping, true);
  for (bool overlap : {false, true}) {
    const auto& set = overlap ? poses.overlapping : poses.free;
    benchmark::RegisterBenchmark(overlap ? "check_fcl_manager_overlap" : "check_fcl_manager",
                                 [&, overlap](benchmark::State& st) {
                                   std::size_t i = 0, wrong = 0;
                                   for (auto _ : st) {
                                     const bool hit = reference.box_hits_world(*query, set[i]);
                                     benchmark::DoNotOptimize(hit);
                                     wrong += hit != overlap;
                                     i = (i + 1) & 1023;
                                   }
                                   if (wrong) st.SkipWithError("reference disagrees");
                                 });
  }

  // Box-box pair tests alone: the walking volume against the rotated table.
  const PlacedShape table = place(Box{Vector3(1.2, 0.8, 0.75)}, at(7.3, 3.6, 0.375, pi / 6));
  const PlacedShape near_free = place(kWalkingVolume, at(7.3, 4.6, 0.9, 0.4));
  const PlacedShape overlapping = place(kWalkingVolume, at(7.5, 3.9, 0.9, 0.4));
  const backends::FclNarrowphase fcl_np;
  for (bool overlap : {false, true}) {
    const PlacedShape& q = overlap ? overlapping : near_free;
    benchmark::RegisterBenchmark(overlap ? "pair_sat_overlap" : "pair_sat", [&](benchmark::State& st) {
      for (auto _ : st) benchmark::DoNotOptimize(exact::intersect(q, table));
    });
    benchmark::RegisterBenchmark(overlap ? "pair_fcl_overlap" : "pair_fcl", [&](benchmark::State& st) {
      for (auto _ : st) benchmark::DoNotOptimize(fcl_np.fcl_intersect(q, table));
    });
  }
  // Other pairs: FCL's route vs htamp's exact test.
  const PlacedShape sphere = place(Sphere{0.3}, at(7.3, 4.2, 0.9));
  const PlacedShape capsule = place(Capsule{0.3, 1.2}, at(7.3, 4.2, 0.9, 0.3));
  benchmark::RegisterBenchmark("pair_sphere_box_exact", [&](benchmark::State& st) {
    for (auto _ : st) benchmark::DoNotOptimize(exact::intersect(sphere, table));
  });
  benchmark::RegisterBenchmark("pair_sphere_box_fcl", [&](benchmark::State& st) {
    for (auto _ : st) benchmark::DoNotOptimize(fcl_np.fcl_intersect(sphere, table));
  });
  benchmark::RegisterBenchmark("pair_capsule_box_exact", [&](benchmark::State& st) {
    for (auto _ : st) benchmark::DoNotOptimize(exact::intersect(capsule, table));
  });
  benchmark::RegisterBenchmark("pair_capsule_box_fcl", [&](benchmark::State& st) {
    for (auto _ : st) benchmark::DoNotOptimize(fcl_np.fcl_intersect(capsule, table));
  });

  const auto rep = bench::run_registered(argc, argv);
  for (const char* k :
       {"check_fcl", "check_primitive", "check_fcl_overlap", "check_primitive_overlap",
        "check_fcl_only", "check_fcl_only_overlap", "check_fcl_manager",
        "check_fcl_manager_overlap", "pair_sat", "pair_sat_overlap", "pair_fcl",
        "pair_fcl_overlap", "pair_sphere_box_exact", "pair_sphere_box_fcl",
        "pair_capsule_box_exact", "pair_capsule_box_fcl"}) {
    const std::string key = std::string(k) + "_ns";
    bench::figure(key.c_str(), rep.ns(k));
  }
  return 0;
}
