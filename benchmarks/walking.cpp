// Walking and standing figures, key=value on the last lines:
//   standing_success, standing_median_ms, standing_p90_ms, standing_rrt_fallbacks,
//   standing_median_configurations
//       standing trajectories walk-ready -> grasp configuration for 100 grasp configurations made
//       by Algorithm 2 (ik/localized_ik.hpp, feet free on the floor) for right-palm targets above a
//       table; walk-ready is placed on each grasp's soles (walk_ready_at); FclBackend world
//       (table) with the robot's link geometry, self-collision on.
//   standing_fixed_feet_*   the same for 100 grasps by Algorithm 1 with both feet fixed at the
//       start (palm moved up to 0.2 m from walk-ready), planned from walk-ready itself.
//   footsteps_median_ms, footsteps_p90_ms, footsteps_success, route_median_ms
//       footsteps (walking/footsteps.hpp) for 100 routes of 3 to 8 m planned by RoutePlanner in a
//       10 x 8 m room with a wall, tables and crates; each footprint checked against the world.
//   volume_depth, volume_width, volume_height   the derived DRC-HUBO walking volume [m]
//   turn_sampled_median_us, turn_capsule_median_us, turn_freely_share, turn_poses
//       a turn on the spot at 1000 valid poses of that room: the volume at every 0.05 rad of a
//       half turn (63 checks, what the edge check makes of it) against RoutePlanner::turns_freely's
//       one capsule query, medians per pose; the share of poses the capsule answers for.

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <optional>
#include <vector>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/collision/robot_geometry.hpp"
#include "htamp/collision/urdf.hpp"
#include "htamp/ik/localized_ik.hpp"
#include "htamp/ik/whole_body_ik.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/walking/footsteps.hpp"
#include "htamp/walking/route_planner.hpp"
#include "htamp/walking/standing.hpp"
#include "htamp/walking/walking_volume.hpp"
#include "support/report.hpp"

namespace {

using namespace htamp;
using namespace htamp::walking;
namespace col = htamp::collision;

Isometry3 at(double x, double y, double z, double yaw = 0) { return Pose2{x, y, yaw}.to_isometry(z); }

const drchubo::Robot& hubo_robot() {
  static const drchubo::Robot robot;
  return robot;
}

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct Standing {
  std::size_t success = 0, total = 0, rrt = 0;
  double median_ms = -1, p90_ms = -1, median_configs = -1;
};

std::pair<Standing, Standing> bench_standing() {
  const drchubo::Robot& hubo = hubo_robot();  // its leg solvers; the bench stance and world are this benchmark's own
  const kin::Model& model = hubo.model;
  col::RobotGeometry geometry = col::load_robot_geometry(drchubo::urdf_path(), model);
  const VectorX walk_ready = drchubo::walk_ready(model);
  {
    kin::Data d(model);
    kin::forward_kinematics(model, d, walk_ready);
    col::allow_pairs_colliding_at(geometry, d.world_T_frame);
  }
  const std::vector<StandingLeg<drchubo::LegIk>> legs = standing_legs(hubo);
  const drchubo::ArmIk left_arm(drchubo::arm_chain(model, drchubo::Side::left));
  const drchubo::ArmIk right_arm(drchubo::arm_chain(model, drchubo::Side::right));
  const Index pelvis = model.frame_id(drchubo::pelvis_frame), torso = model.frame_id(drchubo::torso_frame);
  const Index r_palm = model.frame_id(drchubo::right_palm_frame), l_palm = model.frame_id(drchubo::left_palm_frame);
  ik::HumanoidLimbs<drchubo::LegIk, drchubo::ArmIk> limbs;
  limbs.legs = {{hubo.left_leg.get(), pelvis, legs[0].sole_frame}, {hubo.right_leg.get(), pelvis, legs[1].sole_frame}};
  limbs.arms = {{&left_arm, torso, l_palm}, {&right_arm, torso, r_palm}};

  backends::FclBackend b;
  b.set_robot_geometry(geometry);
  // A table ahead of the start: near edge 0.6 m ahead, top at 0.70 m.
  b.add_object("table", col::Box{Vector3(0.8, 1.6, 0.70)}, at(1.0, 0.0, 0.35));
  const auto self = [&b, &model](const Eigen::Ref<const VectorX>& q) {
    kin::Data d(model);
    kin::forward_kinematics(model, d, q);
    return b.robot_hits_self(std::span<const Isometry3>(d.world_T_frame));
  };

  // Feet free on the floor (x, y, yaw), right palm at the target: Algorithm 2's problem.
  ik::StanceConstraints c;
  constraints::Bounds free = constraints::Bounds::Zero();
  for (int i : {0, 1, 5}) {
    free(i, 0) = -std::numeric_limits<double>::infinity();
    free(i, 1) = std::numeric_limits<double>::infinity();
  }
  for (const auto& l : legs)
    c.feet.push_back({l.sole_frame, constraints::make_tsr(Isometry3::Identity(), Isometry3::Identity(), free), l.sole});
  kin::Data d0(model);
  kin::forward_kinematics(model, d0, walk_ready);
  const Isometry3 palm0 = kin::frame_placement(model, d0, r_palm);

  ik::WholeBodyIkData<kin::Model> wd(model);
  Rng rng(2016);
  std::vector<VectorX> grasps;
  for (int attempt = 0; attempt < 2000 && grasps.size() < 100; ++attempt) {
    Isometry3 target = palm0;
    target.translation() = Vector3(uniform(rng, 0.55, 0.80), uniform(rng, -0.40, 0.10), uniform(rng, 0.80, 1.00));
    c.hand = ik::HandConstraint{r_palm, target, ik::axes::all};
    auto q = ik::find_grasping_configuration(model, limbs, c, pelvis, walk_ready, rng, wd, {}, self);
    if (!q) continue;
    kin::Data d(model);
    kin::forward_kinematics(model, d, *q);
    if (col::robot_in_collision(b, std::span<const Isometry3>(d.world_T_frame))) continue;
    grasps.push_back(*q);
  }

  StandingPlanner<drchubo::LegIk, backends::FclBackend> planner(model, legs, b);
  const auto run = [&](const std::vector<VectorX>& goals, bool place_walk_ready, const char* name) {
    Standing s;
    std::vector<double> ms, configs;
    std::map<std::string, int> why;
    for (const VectorX& q : goals) {
      ++s.total;
      kin::Data d(model);
      kin::forward_kinematics(model, d, q);
      const auto t0 = Clock::now();
      std::optional<VectorX> qw = walk_ready;
      if (place_walk_ready)
        qw = walk_ready_at(model, legs, walk_ready, kin::frame_placement(model, d, legs[0].sole_frame),
                           kin::frame_placement(model, d, legs[1].sole_frame));
      std::optional<StandingResult> res;
      if (qw) res = planner.plan(*qw, q, StopCondition::after_seconds(2.0), rng);
      ms.push_back(ms_since(t0));
      if (res && res->ok()) {
        ++s.success;
        configs.push_back(static_cast<double>(res->path.size()));
        if (res->used_rrt) ++s.rrt;
      } else {
        ++why[!qw ? std::string("walk_ready_at failed") : res->failure.substr(0, res->failure.find(':') + 12)];
      }
    }
    s.median_ms = bench::median(ms);
    s.p90_ms = bench::quantile(ms, 0.9);
    s.median_configs = bench::median(configs);
    std::printf("%s: %zu goals, %zu trajectories (%zu by the RRT)\n", name, s.total, s.success, s.rrt);
    for (const auto& [k, n] : why) std::printf("  failed %d: %s\n", n, k.c_str());
    return s;
  };
  const Standing alg2 = run(grasps, true, "standing (Algorithm 2 grasps, walk-ready on their soles)");
  // Second set: fixed feet at the start, the palm moved from walk-ready (Algorithm 1): the arm
  // and pelvis move much more than in Algorithm 2's grasps (which slide the whole robot).
  std::vector<VectorX> fixed;
  ik::StanceConstraints cf;
  for (const auto& l : legs)
    cf.feet.push_back({l.sole_frame, constraints::make_tsr(kin::frame_placement(model, d0, l.sole_frame),
                                                           Isometry3::Identity(), constraints::Bounds::Zero()), l.sole});
  for (int attempt = 0; attempt < 2000 && fixed.size() < 100; ++attempt) {
    Isometry3 target = palm0;
    target.translation() += Vector3(uniform(rng, 0.0, 0.20), uniform(rng, -0.20, 0.05), uniform(rng, -0.02, 0.20));
    cf.hand = ik::HandConstraint{r_palm, target, ik::axes::all};
    auto q = ik::solve_whole_body_ik_for_grasp(model, limbs, cf, walk_ready, wd, {}, self);
    if (!q) continue;
    kin::Data d(model);
    kin::forward_kinematics(model, d, *q);
    if (col::robot_in_collision(b, std::span<const Isometry3>(d.world_T_frame))) continue;
    fixed.push_back(*q);
  }
  const Standing alg1 = run(fixed, false, "standing (Algorithm 1 grasps, feet fixed at the start)");
  return {alg2, alg1};
}

struct Footsteps {
  std::size_t success = 0, total = 0;
  double median_ms = -1, p90_ms = -1, route_median_ms = -1;
};

// The 10 x 8 m room: a wall with a doorway, two tables, two crates.
void furnish(backends::FclBackend& b) {
  const double h = 2.5;
  b.add_object("wall_mid_s", col::Box{Vector3(0.2, 3.45, h)}, at(5.0, 3.45 / 2, h / 2));
  b.add_object("wall_mid_n", col::Box{Vector3(0.2, 8 - 4.55, h)}, at(5.0, (4.55 + 8) / 2, h / 2));
  b.add_object("table_1", col::Box{Vector3(1.2, 0.8, 0.75)}, at(2.5, 4.2, 0.375));
  b.add_object("table_2", col::Box{Vector3(1.2, 0.8, 0.75)}, at(7.3, 3.6, 0.375, 0.5));
  b.add_object("crate_1", col::Box{Vector3(0.6, 0.6, 1.0)}, at(1.5, 1.5, 0.5));
  b.add_object("crate_2", col::Box{Vector3(0.6, 0.6, 1.0)}, at(8.0, 6.5, 0.5));
}

struct Turns {
  std::size_t poses = 0, freely = 0;
  double sampled_us = -1, capsule_us = -1;
};

// A turn on the spot checked as the edge check samples it (the volume at every 0.05 rad of a half
// turn, 63 poses, up to the first that hits) against RoutePlanner::turns_freely's one capsule query, at 1000 valid poses of
// the room; medians per pose.
Turns bench_turns(const WalkingVolume& v) {
  backends::FclBackend b;
  furnish(b);
  RoutePlanner<backends::FclBackend> planner(b, v, RoomBounds{0, 10, 0, 8});
  Rng rng(7);
  Turns t;
  std::vector<double> sampled, capsule;
  volatile bool sink = false;  // keeps the answers
  while (t.poses < 1000) {
    const Pose2 q{uniform(rng, 0, 10), uniform(rng, 0, 8), uniform(rng, -pi, pi)};
    if (!planner.is_valid(q)) continue;
    ++t.poses;
    auto t0 = Clock::now();
    bool all = true;
    for (int k = 1; k <= 63 && all; ++k) all = planner.is_valid(Pose2{q.x, q.y, wrap_angle(q.yaw + k * 0.05)});
    sampled.push_back(1e3 * ms_since(t0));
    t0 = Clock::now();
    const bool freely = planner.turns_freely(q);
    capsule.push_back(1e3 * ms_since(t0));
    t.freely += freely;
    sink = all || freely;
  }
  (void)sink;
  t.sampled_us = bench::median(sampled);
  t.capsule_us = bench::median(capsule);
  return t;
}

Footsteps bench_footsteps(const WalkingVolume& v) {
  backends::FclBackend b;
  furnish(b);
  const RoomBounds room{0, 10, 0, 8};
  RoutePlanner<backends::FclBackend> planner(b, v, room);
  const FootstepParams p = drchubo::footstep_params();
  const auto footprint_clear = [&](Foot foot, const Pose2& sole) {
    const SoleBox sb = sole_box(p, foot);
    const Pose2 c = sole_box_pose(p, foot, sole);
    if (c.x < room.x_min + 0.15 || c.x > room.x_max - 0.15 || c.y < room.y_min + 0.15 || c.y > room.y_max - 0.15)
      return false;
    return !b.shape_hits_world(col::Box{Vector3(2 * sb.hx, 2 * sb.hy, 0.02)}, c.to_isometry(0.011));
  };
  Rng rng(42);
  Footsteps f;
  std::vector<double> ms, route_ms;
  std::vector<Pose2> route;
  for (int attempt = 0; attempt < 1000 && f.total < 100; ++attempt) {
    const Pose2 a{uniform(rng, 0, 10), uniform(rng, 0, 8), uniform(rng, -pi, pi)};
    const Pose2 g{uniform(rng, 0, 10), uniform(rng, 0, 8), uniform(rng, -pi, pi)};
    const double dist = std::hypot(g.x - a.x, g.y - a.y);
    if (dist < 3 || dist > 8 || !planner.is_valid(a) || !planner.is_valid(g)) continue;
    const auto t0 = Clock::now();
    const auto r = planner.plan(a, g, StopCondition::after_iterations(20000), rng, route);
    route_ms.push_back(ms_since(t0));
    if (!r.solved()) continue;
    ++f.total;
    const auto t1 = Clock::now();
    const FootstepResult steps = plan_footsteps(route, p, footprint_clear);
    ms.push_back(ms_since(t1));
    if (steps.ok()) ++f.success;
  }
  f.median_ms = bench::median(ms);
  f.p90_ms = bench::quantile(ms, 0.9);
  f.route_median_ms = bench::median(route_ms);
  return f;
}

}  // namespace

int main() {
  const WalkingVolume v = derive_walking_volume(hubo_robot());
  const Footsteps f = bench_footsteps(v);
  const auto [s, s1] = bench_standing();
  const Turns t = bench_turns(v);
  bench::figure("turn_poses", static_cast<double>(t.poses));
  bench::figure("turn_freely_share", static_cast<double>(t.freely) / static_cast<double>(t.poses));
  bench::figure("turn_sampled_median_us", t.sampled_us);
  bench::figure("turn_capsule_median_us", t.capsule_us);
  bench::figure("volume_depth", v.body.box.size.x());
  bench::figure("volume_width", v.body.box.size.y());
  bench::figure("volume_height", v.body.box.size.z());
  bench::figure("footsteps_routes", static_cast<double>(f.total));
  bench::figure("footsteps_success", static_cast<double>(f.success));
  bench::figure("footsteps_median_ms", f.median_ms);
  bench::figure("footsteps_p90_ms", f.p90_ms);
  bench::figure("route_median_ms", f.route_median_ms);
  bench::figure("standing_total", static_cast<double>(s.total));
  bench::figure("standing_success", static_cast<double>(s.success));
  bench::figure("standing_median_ms", s.median_ms);
  bench::figure("standing_p90_ms", s.p90_ms);
  bench::figure("standing_rrt_fallbacks", static_cast<double>(s.rrt));
  bench::figure("standing_median_configurations", s.median_configs);
  bench::figure("standing_fixed_feet_total", static_cast<double>(s1.total));
  bench::figure("standing_fixed_feet_success", static_cast<double>(s1.success));
  bench::figure("standing_fixed_feet_median_ms", s1.median_ms);
  bench::figure("standing_fixed_feet_p90_ms", s1.p90_ms);
  bench::figure("standing_fixed_feet_rrt_fallbacks", static_cast<double>(s1.rrt));
  bench::figure("standing_fixed_feet_median_configurations", s1.median_configs);
  return 0;
}
