// Route planning in SE(2) with the walking volume, on both collision backends.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/backends/primitive/backend.hpp"
#include "htamp/planning/path.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/walking/footsteps.hpp"
#include "htamp/walking/route_planner.hpp"

#include "support/allocation_counter.hpp"  // repeated queries are checked to allocate nothing

using namespace htamp;
using namespace htamp::walking;
namespace col = htamp::collision;

namespace {

Isometry3 at(double x, double y, double z, double yaw = 0) { return Pose2{x, y, yaw}.to_isometry(z); }

const WalkingVolume& drchubo_volume() {
  // In the bench stance (forearms forward: 0.61 m deep), which the figures below were set for.
  static const WalkingVolume v = [] {
    const drchubo::Robot r;
    return derive_walking_volume(r.model, drchubo::walk_ready(r.model), r.geometry, walking_volume_source(r));
  }();
  return v;
}

// A synthetic volume (so the passage test does not hang on the DRC-HUBO's 9 cm width-depth gap).
WalkingVolume slab_volume(double depth, double width) {
  WalkingVolume v;
  v.body.box = col::Box{Vector3(depth, width, 1.4)};
  v.body.base_T_shape = at(0, 0, 0.7);
  return v;
}

// Independent check of one pose: the body box (and held box) inside the room and clear.
template <class B>
bool pose_clear(const B& b, const WalkingVolume& v, const RoomBounds& room, const Pose2& p) {
  const auto inside = [&](const VolumeShape& s) {
    const Isometry3 T = WalkingVolume::world_T(p, s);
    const Vector3 h = s.box.half_extents();
    for (int i = 0; i < 8; ++i) {
      const Vector3 c = T * Vector3((i & 1 ? 1 : -1) * h.x(), (i & 2 ? 1 : -1) * h.y(), (i & 4 ? 1 : -1) * h.z());
      if (c.x() < room.x_min || c.x() > room.x_max || c.y() < room.y_min || c.y() > room.y_max) return false;
    }
    return true;
  };
  if (!inside(v.body) || b.shape_hits_world(v.body.box, WalkingVolume::world_T(p, v.body))) return false;
  return !v.held || (inside(*v.held) && !b.shape_hits_world(v.held->box, WalkingVolume::world_T(p, *v.held)));
}

// Every pose of the route, densified to 5 mm / 0.01 rad, clears the world.
template <class B>
void require_route_clear(const B& b, const WalkingVolume& v, const RoomBounds& room,
                         const std::vector<Pose2>& route) {
  REQUIRE(route.size() >= 2);
  const plan::SE2Space space(room.x_min, room.x_max, room.y_min, room.y_max, 0.5);
  const auto dense = plan::densify(space, route, 0.005);
  for (const Pose2& p : dense) {
    INFO("pose " << p.x << " " << p.y << " " << p.yaw);
    REQUIRE(pose_clear(b, v, room, p));
  }
}

// A 8 x 5 m room, two tables and a crate in the middle (passable south and north of it).
template <class B>
void furnish(B& b) {
  b.add_object("table_a", col::Box{Vector3(1.2, 0.8, 0.75)}, at(2.0, 0.8, 0.375));
  b.add_object("table_b", col::Box{Vector3(1.2, 0.8, 0.75)}, at(6.0, 4.0, 0.375, 0.4));
  b.add_object("crate", col::Box{Vector3(0.8, 1.6, 1.0)}, at(4.0, 2.5, 0.5));
}
const RoomBounds room{0, 8, 0, 5};
// The DRC-HUBO's footstep limits (its FootstepParams), for walk_forward and choose_headings.
RouteParams drchubo_step_limits() {
  RouteParams rp;
  rp.forward_step = 0.15, rp.backward_step = 0.12, rp.lateral_step = 0.025, rp.turn_step = 0.2;
  return rp;
}

}  // namespace

TEMPLATE_TEST_CASE("routes clear the world with the walking volume at every pose", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  furnish(b);
  const WalkingVolume& v = drchubo_volume();
  RoutePlanner<TestType> planner(b, v, room);
  Rng rng(7);
  std::vector<Pose2> route;
  const Pose2 from{1.0, 2.5, 0.0}, to{7.0, 2.0, 1.5};
  const auto r = planner.plan(from, to, StopCondition::after_iterations(20000), rng, route);
  INFO(to_string(r.status));
  REQUIRE(r.solved());
  CHECK(route.front() == from);
  CHECK(route.back() == to);
  require_route_clear(b, v, room, route);
  CHECK(planner.check_route(route));
  // A route must cross the crate's row: straight through it is blocked.
  CHECK_FALSE(planner.check_route({from, to}));

  SECTION("holding: the held object's box is in the check") {
    Isometry3 base_T_obj = at(0.6, 0, 0.9);
    const WalkingVolume h = with_held_object(v, base_T_obj, col::Box{Vector3(0.3, 0.3, 0.3)});
    planner.set_volume(h);
    // A post that only the held object's box reaches (0.75 m ahead of the base).
    const Pose2 probe{1.0, 3.5, 0.0};
    b.add_object("post", col::Box{Vector3(0.1, 0.1, 1.8)}, at(probe.x + 0.75, probe.y, 0.9));
    CHECK_FALSE(planner.is_valid(probe));
    CHECK_FALSE(pose_clear(b, h, room, probe));
    CHECK(RoutePlanner<TestType>(b, v, room).is_valid(probe));
    CHECK(pose_clear(b, v, room, probe));
    const auto rh = planner.plan(from, to, StopCondition::after_iterations(20000), rng, route);
    REQUIRE(rh.solved());
    require_route_clear(b, h, room, route);
  }
  SECTION("ignored objects are not hit") {
    const auto crate = *b.find_object("crate");
    const Pose2 in_crate{4.0, 2.5, 0.0};
    CHECK_FALSE(planner.is_valid(in_crate));
    planner.set_ignore(std::span<const col::ObjectId>(&crate, 1));
    CHECK(planner.is_valid(in_crate));
  }
  SECTION("outside the room is invalid") {
    CHECK_FALSE(planner.is_valid({0.2, 2.5, 0.0}));
    CHECK_FALSE(planner.is_valid({7.9, 2.5, 0.0}));
  }
}

// Two walks one after the other, joined and shortened as one (the planner's consecutive walks): the
// joined route is shorter than the two together, keeps its ends and clears the world; a route that
// does not pass the check is refused and left as it was.
TEMPLATE_TEST_CASE("a pose said to turn freely is clear at every heading", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  furnish(b);
  RoutePlanner<TestType> planner(b, drchubo_volume(), room, drchubo_step_limits());
  int freely = 0, fits_not_freely = 0;
  for (double x = 0.3; x < 8; x += 0.1)
    for (double y = 0.3; y < 5; y += 0.1) {
      const Pose2 q{x, y, 0.0};
      if (planner.turns_freely(q)) {
        ++freely;
        for (int k = 0; k < 128; ++k) {
          INFO("at " << x << " " << y << " heading bin " << k);
          REQUIRE(planner.is_valid(Pose2{x, y, -pi + k * pi / 64}));
        }
      } else if (planner.is_valid(q)) {
        ++fits_not_freely;
      }
    }
  CHECK(freely > 1000);          // most of the room is open
  CHECK(fits_not_freely > 100);  // by the tables, the crate and the walls it only fits
}

TEMPLATE_TEST_CASE("routes walked one after the other are shortened as one", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  furnish(b);
  const WalkingVolume& v = drchubo_volume();
  RoutePlanner<TestType> planner(b, v, room);
  Rng rng(11);
  const Pose2 from{1.0, 2.5, 0.0}, mid{4.0, 4.4, 0.0}, to{7.0, 2.0, 1.5};
  std::vector<Pose2> first, second;
  REQUIRE(planner.plan(from, mid, StopCondition::after_iterations(20000), rng, first).solved());
  REQUIRE(planner.plan(mid, to, StopCondition::after_iterations(20000), rng, second).solved());
  std::vector<Pose2> joined = first;
  joined.insert(joined.end(), second.begin() + 1, second.end());
  const plan::SE2Space space(room.x_min, room.x_max, room.y_min, room.y_max, 0.5);
  const double before = plan::path_length(space, joined);
  std::vector<Pose2> route = joined;
  const RouteResult r = planner.shorten(route, rng);
  REQUIRE(r.solved());
  CHECK(route.front() == from);
  CHECK(route.back() == to);
  CHECK(plan::path_length(space, route) < before - 0.05);  // the detour through mid is cut
  require_route_clear(b, v, room, route);

  std::vector<Pose2> through_crate{from, to};
  CHECK(planner.shorten(through_crate, rng).status == Status::InvalidStart);
  CHECK(through_crate == std::vector<Pose2>{from, to});
}

// Walking as a humanoid walks: a route planned sideways in the open is walked facing along it (far
// fewer steps at the DRC-HUBO's limits: 0.15 m forward, 0.025 m sideways per step), its ends kept
// and every pose clear; without step limits nothing changes.
TEMPLATE_TEST_CASE("a route walked sideways in the open is walked facing along it", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  furnish(b);
  const WalkingVolume& v = drchubo_volume();
  const RouteParams rp = drchubo_step_limits();
  RoutePlanner<TestType> planner(b, v, room, rp);
  const Pose2 from{0.8, 2.5, pi / 2}, to{3.0, 2.5, pi / 2};  // 2.2 m to the robot's right: 88 sidesteps
  std::vector<Pose2> route{from, to};
  REQUIRE(planner.check_route(route));
  const double saved = planner.walk_forward(route);
  CHECK(saved > 50);  // turn (8), walk (15), turn back (8), against 88
  CHECK(route.front() == from);
  CHECK(route.back() == to);
  CHECK(route.size() > 2);
  require_route_clear(b, v, room, route);
  const auto steps = plan_footsteps(route, drchubo::footstep_params(), [](Foot, const Pose2&) { return true; });
  REQUIRE(steps.ok());
  CHECK(steps.steps.size() < 45);

  std::vector<Pose2> as_planned{from, to};
  CHECK(RoutePlanner<TestType>(b, v, room).walk_forward(as_planned) == 0);
  CHECK(as_planned == std::vector<Pose2>{from, to});
}

// A walk round a table's corner pulled in (RoutePlanner::pull_tight): an L walked facing along
// each leg (up past the table's west side, turn, east over it) becomes a polygon closer to the
// corner, shorter, in no more steps, still facing along each piece, its ends kept and every pose
// clear. The straight line between the ends crosses the table, so the corner cannot go.
TEMPLATE_TEST_CASE("a walk round a table's corner is pulled in", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  furnish(b);  // table_a spans x 1.4 to 2.6, y 0.4 to 1.2
  const WalkingVolume& v = drchubo_volume();
  RoutePlanner<TestType> planner(b, v, room, drchubo_step_limits());
  const Pose2 from{0.8, 0.5, pi / 2}, corner{0.8, 2.2, pi / 2}, turned{0.8, 2.2, 0.0}, to{2.3, 2.2, 0.0};
  std::vector<Pose2> route{from, corner, turned, to};
  REQUIRE(planner.check_route(route));
  REQUIRE_FALSE(planner.check_route({from, Pose2{to.x, to.y, from.yaw}}));
  const auto length = [](const std::vector<Pose2>& r) {
    double l = 0;
    for (std::size_t k = 1; k < r.size(); ++k) l += std::hypot(r[k].x - r[k - 1].x, r[k].y - r[k - 1].y);
    return l;
  };
  const double before = length(route), steps_before = planner.route_steps(route);
  const double saved = planner.pull_tight(route);
  INFO("length " << before << " -> " << length(route) << ", steps " << steps_before << " -> " << planner.route_steps(route));
  CHECK(length(route) < before - 0.4);  // 3.2 m to 2.59 m when written, in 30 steps as before
  CHECK(saved == steps_before - planner.route_steps(route));
  CHECK(saved >= 0);
  CHECK(route.front() == from);
  CHECK(route.back() == to);
  require_route_clear(b, v, room, route);
  // Every piece that translates faces along itself.
  for (std::size_t k = 1; k < route.size(); ++k) {
    const Pose2 &p = route[k - 1], &q = route[k];
    if (std::hypot(q.x - p.x, q.y - p.y) < 1e-9) continue;
    CHECK(p.yaw == Approx(q.yaw).margin(1e-9));
    CHECK(std::abs(angle_difference(std::atan2(q.y - p.y, q.x - p.x), p.yaw)) < 1e-6);
  }

  SECTION("with the robot's footstep model, the footstep planner takes no more steps") {
    RouteParams rp = drchubo_step_limits();
    rp.footstep_model = drchubo::footstep_params();
    RoutePlanner<TestType> counted(b, v, room, rp);
    std::vector<Pose2> l{from, corner, turned, to};
    const auto all_clear = [](Foot, const Pose2&) { return true; };
    const auto was = plan_footsteps(l, drchubo::footstep_params(), all_clear);
    REQUIRE(was.ok());
    CHECK(counted.pull_tight(l) >= 0);
    CHECK(length(l) < before - 0.4);
    const auto now = plan_footsteps(l, drchubo::footstep_params(), all_clear);
    REQUIRE(now.ok());
    CHECK(now.steps.size() <= was.steps.size());
    require_route_clear(b, v, room, l);
  }
  SECTION("with the robot's footstep model, a small turn between two walks is made while walking") {
    // North of the crate, two faced walks with a 0.1 rad turn on the spot between them: 8 + 1 +
    // 9 increments (counted segment by segment), where walking into the turn takes 8 + 9.
    RouteParams rp = drchubo_step_limits();
    rp.footstep_model = drchubo::footstep_params();
    RoutePlanner<TestType> counted(b, v, room, rp);
    const Pose2 s0{0.8, 4.3, 0.0}, s1{2.0, 4.3, 0.0}, s1t{2.0, 4.3, 0.1}, s2{2.0 + 1.2 * std::cos(0.1), 4.3 + 1.2 * std::sin(0.1), 0.1};
    std::vector<Pose2> bent{s0, s1, s1t, s2};
    REQUIRE(counted.check_route(bent));
    const auto all_clear = [](Foot, const Pose2&) { return true; };
    const std::size_t was = plan_footsteps(bent, drchubo::footstep_params(), all_clear).steps.size();
    const double merged = counted.pull_tight(bent);
    CHECK(merged >= 1);
    // The footstep planner already takes the turn within the walk's steps (past the waypoints),
    // so the footsteps are no more, not fewer.
    CHECK(plan_footsteps(bent, drchubo::footstep_params(), all_clear).steps.size() <= was);
    CHECK(bent.front() == s0);
    CHECK(bent.back() == s2);
    require_route_clear(b, v, room, bent);
  }
  SECTION("a straight walk and a planner without step limits are left as they were") {
    std::vector<Pose2> straight{turned, to};
    CHECK(planner.pull_tight(straight) == 0);
    CHECK(straight == std::vector<Pose2>{turned, to});
    std::vector<Pose2> l{from, corner, turned, to};
    CHECK(RoutePlanner<TestType>(b, v, room).pull_tight(l) == 0);
    CHECK(l == std::vector<Pose2>{from, corner, turned, to});
  }
}

// A corner between two walks facing along themselves is walked round on an arc, turning as it goes
// (RoutePlanner::round_corners), not stopped at to turn on the spot.
TEMPLATE_TEST_CASE("a corner between two faced walks is walked round, turning as it goes", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  furnish(b);
  const WalkingVolume& v = drchubo_volume();
  RouteParams rp = drchubo_step_limits();
  rp.footstep_model = drchubo::footstep_params();
  RoutePlanner<TestType> planner(b, v, room, rp);
  // North of the crate and table_a: east 2 m, a quarter turn on the spot, south 1.8 m.
  const Pose2 from{0.8, 4.2, 0.0}, corner{2.8, 4.2, 0.0}, turned{2.8, 4.2, -pi / 2}, to{2.8, 2.4, -pi / 2};
  std::vector<Pose2> route{from, corner, turned, to};
  REQUIRE(planner.check_route(route));
  const auto all_clear = [](Foot, const Pose2&) { return true; };
  const std::size_t footsteps_before = plan_footsteps(route, drchubo::footstep_params(), all_clear).steps.size();
  const double steps_before = planner.route_steps(route), length_before = planar_length(route);
  const double saved = planner.round_corners(route);
  INFO("steps " << steps_before << " -> " << planner.route_steps(route) << ", length " << length_before << " -> "
                << planar_length(route));
  // 14 + 8 + 12 increments when written; the arc's 8 chords take the turn and 1.2 m of the walks.
  CHECK(saved >= 6);
  CHECK(saved == steps_before - planner.route_steps(route));
  CHECK(planar_length(route) < length_before - 0.1);
  CHECK(route.front() == from);
  CHECK(route.back() == to);
  CHECK(plan_footsteps(route, drchubo::footstep_params(), all_clear).steps.size() < footsteps_before);
  require_route_clear(b, v, room, route);
  // No turn on the spot is left, and each motion that turns as it goes is one increment.
  for (std::size_t k = 1; k < route.size(); ++k) {
    const Pose2 &p = route[k - 1], &q = route[k];
    CHECK(std::hypot(q.x - p.x, q.y - p.y) > 1e-6);
    if (std::abs(angle_difference(p.yaw, q.yaw)) > 1e-9) CHECK(centre_increments(p, q, drchubo::footstep_params()) == 1);
  }

  SECTION("where something stands inside the corner, the arc is tighter and clears it") {
    // A pillar inside the corner, in the way of the wider arcs.
    TestType tight;
    furnish(tight);
    tight.add_object("pillar", col::Box{Vector3(0.1, 0.1, 1.0)}, at(2.15, 3.55, 0.5));
    RoutePlanner<TestType> blocked(tight, v, room, rp);
    std::vector<Pose2> l{from, corner, turned, to};
    REQUIRE(blocked.check_route(l));
    const double tighter = blocked.round_corners(l);
    CHECK(tighter >= 1);
    CHECK(tighter < saved);
    CHECK(planar_length(l) > planar_length(route));
    require_route_clear(tight, v, room, l);
  }
  SECTION("a planner without step limits leaves the route as it was") {
    std::vector<Pose2> l{from, corner, turned, to};
    CHECK(RoutePlanner<TestType>(b, v, room).round_corners(l) == 0);
    CHECK(l == std::vector<Pose2>{from, corner, turned, to});
  }
}

// The headings of a route's interior waypoints chosen for the steps (RoutePlanner::choose_headings):
// an arc planned with its headings twisted (as RRT-connect's samples leave them) is walked facing
// along each piece, where it keeps every waypoint where it was and both ends as they were.
TEMPLATE_TEST_CASE("a route's twisted headings are chosen again for the fewest steps", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  furnish(b);
  const WalkingVolume& v = drchubo_volume();
  const RouteParams rp = drchubo_step_limits();
  RoutePlanner<TestType> planner(b, v, room, rp);
  std::vector<Pose2> route{{0.5, 2.5, 0.0}, {1.1, 2.9, 2.4}, {1.8, 3.0, -2.0}, {2.4, 2.6, 1.5}, {3.0, 2.5, 0.0}};
  REQUIRE(planner.check_route(route));
  const std::vector<Pose2> planned = route;
  const double before = planner.route_steps(route);
  const double saved = planner.choose_headings(route);
  INFO("steps " << before << " -> " << planner.route_steps(route));
  CHECK(saved == before - planner.route_steps(route));
  CHECK(planner.route_steps(route) < 0.5 * before);
  REQUIRE(planner.check_route(route));
  require_route_clear(b, v, room, route);
  CHECK(route.front() == planned.front());
  CHECK(route.back() == planned.back());
  for (const Pose2& q : route) {  // only headings change: every pose is at a planned waypoint
    bool at_waypoint = false;
    for (const Pose2& w : planned) at_waypoint = at_waypoint || (q.x == w.x && q.y == w.y);
    CHECK(at_waypoint);
  }
  // Without step limits nothing changes.
  std::vector<Pose2> as_planned = planned;
  CHECK(RoutePlanner<TestType>(b, v, room).choose_headings(as_planned) == 0);
  CHECK(as_planned == planned);
}

// From a table to the table behind the robot: at the first only the short turn fits (to walk
// away backwards), at the second only the robot facing it (forwards); one facing walk serves both
// only if it turns a little further out, where the volume turns both ways.
TEMPLATE_TEST_CASE("a walk between two tables facing each other turns where it can turn round", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  b.add_object("table_a", col::Box{Vector3(0.6, 1.2, 0.8)}, at(4.8, 2.5, 0.4));
  b.add_object("table_b", col::Box{Vector3(0.6, 1.2, 0.8)}, at(1.2, 2.5, 0.4));
  const WalkingVolume v = slab_volume(0.5, 0.9);  // half-diagonal 0.51 m: turning round needs that
  const RouteParams rp = drchubo_step_limits();
  RoutePlanner<TestType> planner(b, v, room, rp);
  const Pose2 from{4.2, 2.5, 0.0}, to{1.8, 2.5, pi};  // each 0.05 m from its table, facing it
  std::vector<Pose2> route{from, to};
  REQUIRE(planner.check_route(route));  // translated while turning round: 2.4 m sideways at worst
  CHECK_FALSE(planner.is_valid({4.2, 2.5, pi / 2}));  // at the table the volume cannot turn round
  CHECK(planner.route_steps(route) == 96);
  planner.walk_forward(route);
  require_route_clear(b, v, room, route);
  CHECK(route.front() == from);
  CHECK(route.back() == to);
  CHECK(planner.route_steps(route) < 45);  // turn round (16), walk 2 m (14), and the short steps out and in

  SECTION("it steps back from the table no further than the turn needs") {
    // The volume turns round clear of table_a from 0.515 m off its edge (the half-diagonal) plus
    // the check's margin: some 0.23 m back from the stance, 0.25 m on 2.5 cm steps, 0.30 m on the
    // round 15 cm ones.
    const Pose2 side{3.0, 1.0, -pi / 2};
    std::vector<Pose2> out{from, side};
    REQUIRE(planner.check_route(out));
    planner.walk_forward(out);
    require_route_clear(b, v, room, out);
    REQUIRE(out.size() >= 3);
    const double back = std::hypot(out[1].x - from.x, out[1].y - from.y);
    CHECK(back > 0.2);
    CHECK(back < 0.26);
  }
}

// walk_forward's length weight (HumanoidGeometry::keep_short, GeometryParams::max_detour): the
// fewest-step walk from a stance at a table steps back to turn and walks out facing along; with a
// weight per metre on length the walk is shorter and takes more steps, still clear. The edge checks
// kept by remember_motions change nothing.
TEMPLATE_TEST_CASE("walk_forward with a weight on length walks shorter in more steps", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  b.add_object("table_a", col::Box{Vector3(0.6, 1.2, 0.8)}, at(4.8, 2.5, 0.4));
  const WalkingVolume v = slab_volume(0.5, 0.9);
  RoutePlanner<TestType> planner(b, v, room, drchubo_step_limits());
  const Pose2 from{4.2, 2.5, 0.0}, to{3.6, 1.6, 0.0};  // facing the table, then 1 m to one side of it
  const std::vector<Pose2> planned{from, to};
  REQUIRE(planner.check_route(planned));
  std::vector<Pose2> fewest = planned, weighted = planned;
  planner.walk_forward(fewest);
  planner.walk_forward(weighted, 100.0);
  require_route_clear(b, v, room, fewest);
  require_route_clear(b, v, room, weighted);
  CAPTURE(planar_length(planned), planar_length(fewest), planar_length(weighted), planner.route_steps(planned),
          planner.route_steps(fewest), planner.route_steps(weighted));
  CHECK(planar_length(weighted) < planar_length(fewest) - 0.1);
  CHECK(planner.route_steps(weighted) > planner.route_steps(fewest));
  CHECK(planner.route_steps(weighted) < planner.route_steps(planned));  // still walked better than as planned
  CHECK(weighted.front() == from);
  CHECK(weighted.back() == to);
  planner.remember_motions(true);
  for (const double weight : {0.0, 100.0}) {
    std::vector<Pose2> again = planned;
    planner.walk_forward(again, weight);
    CHECK(again == (weight == 0 ? fewest : weighted));
    planner.walk_forward(again = planned, weight);  // answered from the kept checks
    CHECK(again == (weight == 0 ? fewest : weighted));
  }
  planner.remember_motions(false);
}

// From a table, out through a doorway, to a post (the swap scenario's walk from table B to its
// switch, seed 20, as the search planned it): the volume can turn neither in the doorway nor by the
// post, and the long segment between them turns as it goes, walked largely sideways. Cut into
// pieces, it is walked turning part of the way along and facing where it goes: 84 steps (95 with
// the segment whole), against 137 as planned.
TEMPLATE_TEST_CASE("a long segment that turns as it goes is walked facing along it between its ends",
                   "[walking][route]", backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  // A wall along y = 0.6 with a 1 m doorway at x in [1.5, 2.5], and a post to the south-west.
  b.add_object("wall_w", col::Box{Vector3(1.45, 0.1, 2.0)}, at(0.775, 0.6, 1.0));
  b.add_object("wall_e", col::Box{Vector3(0.5, 0.1, 2.0)}, at(2.75, 0.6, 1.0));
  b.add_object("post", col::Box{Vector3(0.3, 0.3, 0.75)}, at(1.2, -2.1, 0.375));
  b.add_object("table", col::Box{Vector3(1.0, 0.6, 0.85)}, at(2.0, 1.8, 0.425));
  const RoomBounds hall{-3, 3, -2.5, 2.5};
  const WalkingVolume v = slab_volume(0.651, 0.906);  // the DRC-HUBO's walk-ready extent
  const RouteParams rp = drchubo_step_limits();
  RoutePlanner<TestType> planner(b, v, hall, rp);
  const Pose2 from{2.3114, 1.1262, 1.7226}, to{0.6727, -1.8321, -0.7443};
  std::vector<Pose2> route{from, {2.1141, 0.7574, 2.371}, {1.9574, 0.4895, 2.524}, {0.7656, -1.5084, -0.293}, to};
  REQUIRE(planner.check_route(route));
  const double before = planner.route_steps(route);
  planner.walk_forward(route);
  require_route_clear(b, v, hall, route);
  CHECK(route.front() == from);
  CHECK(route.back() == to);
  INFO("steps " << before << " -> " << planner.route_steps(route));
  CHECK(planner.route_steps(route) < 0.65 * before);
}
// A stance in the 1.1 m gap between a wall and a table, facing the table: the DRC-HUBO's volume
// fits there facing it or turned square, not in between (its half-diagonal is 0.56 m), so it
// leaves by stepping straight sideways to where it can turn: past the table's corner, on the
// nearer side.
TEMPLATE_TEST_CASE("a stance in a gap it fits only facing one way is left sideways to where it can turn",
                   "[walking][route]", backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  b.add_object("table", col::Box{Vector3(0.6, 1.2, 0.85)}, at(-1.6, 0.0, 0.425));
  const RoomBounds hall{-3, 3, -2.5, 2.5};
  const WalkingVolume v = slab_volume(0.651, 0.906);
  RoutePlanner<TestType> planner(b, v, hall, drchubo_step_limits());
  const Pose2 stance{-2.40, -0.31, 0.0};
  REQUIRE(planner.is_valid(stance));
  CHECK_FALSE(planner.is_valid({stance.x, stance.y, pi / 4}));
  const std::optional<Pose2> out = planner.turning_room(stance, 1.0);
  REQUIRE(out.has_value());
  CHECK(out->x == Approx(stance.x));
  CHECK(out->yaw == stance.yaw);
  CHECK(out->y < -0.6);  // past the table's corner (-1.9, -0.6)
  CHECK(out->y > -1.0);  // the first such pose, 5 cm apart
  for (int k = 0; k < 8; ++k) CHECK(planner.is_valid({out->x, out->y, k * pi / 4}));
  CHECK(planner.check_route({stance, *out}));
  require_route_clear(b, v, hall, {stance, *out});
  // Where it can turn it stays; with too little reach there is no way out.
  const Pose2 open{0.0, 0.0, 0.3};
  CHECK(planner.turning_room(open, 1.0) == std::optional<Pose2>(open));
  CHECK_FALSE(planner.turning_room(stance, 0.3).has_value());
}

TEMPLATE_TEST_CASE("a passage narrower than the volume's width is passed sideways", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  // A 1 m thick wall across the room at x = 3 with a 0.7 m corridor through it; the volume is 0.5
  // deep and 0.9 wide (less than the corridor's length): it fits only turned within ~10 degrees of
  // sideways.
  const double gap_lo = 1.15, gap_hi = 1.85, t = 1.0;
  b.add_object("wall_s", col::Box{Vector3(t, gap_lo, 2.5)}, at(3.0, gap_lo / 2, 1.25));
  b.add_object("wall_n", col::Box{Vector3(t, 3.0 - gap_hi, 2.5)}, at(3.0, (gap_hi + 3.0) / 2, 1.25));
  const RoomBounds small{0, 7, 0, 3};
  const WalkingVolume v = slab_volume(0.5, 0.9);
  RoutePlanner<TestType> planner(b, v, small);
  Rng rng(11);
  std::vector<Pose2> route;
  const Pose2 from{1.0, 1.5, 0.0}, to{5.5, 1.5, 0.0};  // facing the direction of travel
  CHECK_FALSE(planner.is_valid({3.0, 1.5, 0.0}));       // facing the gap: too wide
  CHECK(planner.is_valid({3.0, 1.5, pi / 2}));          // sideways: fits
  const auto r = planner.plan(from, to, StopCondition::after_iterations(200000), rng, route);
  INFO(to_string(r.status) << " iterations " << r.rrt.iterations);
  REQUIRE(r.solved());
  require_route_clear(b, v, small, route);
  // In the wall's plane the heading is within a few degrees of +-90 degrees of the travel (+x).
  const plan::SE2Space space(0, 7, 0, 3, 0.5);
  int in_gap = 0;
  for (const Pose2& p : plan::densify(space, route, 0.005))
    if (std::abs(p.x - 3.0) < 0.01) {
      ++in_gap;
      CHECK(std::abs(std::sin(p.yaw)) > 0.97);
    }
  CHECK(in_gap > 0);

  SECTION("walked forward where it can be, the passage is still passed sideways") {
    RoutePlanner<TestType> walker(b, v, small, drchubo_step_limits());
    walker.walk_forward(route);
    require_route_clear(b, v, small, route);
    CHECK(route.front() == from);
    CHECK(route.back() == to);
    int sideways = 0;
    for (const Pose2& p : plan::densify(space, route, 0.005))
      if (std::abs(p.x - 3.0) < 0.01) {
        ++sideways;
        CHECK(std::abs(std::sin(p.yaw)) > 0.97);
      }
    CHECK(sideways > 0);
  }

  SECTION("the same passage is refused to a volume deeper than the gap") {
    RoutePlanner<TestType> fat(b, slab_volume(0.75, 0.9), small);
    const auto rf = fat.plan(from, to, StopCondition::after_iterations(3000), rng, route);
    CHECK(rf.status == Status::Stopped);
    CHECK(route.empty());
  }
}

TEMPLATE_TEST_CASE("a route through a closed wall is refused at the stop condition", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  b.add_object("wall", col::Box{Vector3(0.2, 5.0, 2.5)}, at(4.0, 2.5, 1.25));
  RoutePlanner<TestType> planner(b, drchubo_volume(), room);
  Rng rng(3);
  std::vector<Pose2> route;
  const auto r = planner.plan({1.0, 2.5, 0.0}, {7.0, 2.5, 0.0}, StopCondition::after_iterations(2000), rng, route);
  CHECK(r.status == Status::Stopped);
  CHECK(r.rrt.iterations == 2000);
  CHECK(route.empty());
  const auto s = planner.plan_via_star({1.0, 2.5, 0.0}, {1.0, 2.5, 0.0}, {7.0, 2.5, 0.0},
                                       StopCondition::after_iterations(2000), rng, route);
  CHECK(s.status == Status::Stopped);
  // An invalid goal is said so.
  CHECK(planner.plan({1.0, 2.5, 0.0}, {4.0, 2.5, 0.0}, StopCondition::after_iterations(10), rng, route).status ==
        Status::InvalidGoal);
}

TEMPLATE_TEST_CASE("the star roadmap answers from its edges and keeps routes clear", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  furnish(b);
  const WalkingVolume& v = drchubo_volume();
  RouteParams rp;
  rp.star_straight_first = false;  // every answer through the star's edges
  RoutePlanner<TestType> planner(b, v, room, rp);
  Rng rng(5);
  std::vector<Pose2> route;
  const Pose2 centre{1.0, 2.5, 0.0};
  const std::vector<Pose2> goals{{7.0, 2.0, 1.5}, {6.5, 0.7, -0.5}, {2.5, 4.2, 3.0}, {5.0, 1.0, 0.0}};
  for (const Pose2& g : goals) REQUIRE(planner.is_valid(g));
  for (std::size_t i = 0; i < goals.size(); ++i)
    for (std::size_t j = 0; j < goals.size(); ++j) {
      if (i == j) continue;
      const auto r = planner.plan_via_star(centre, goals[i], goals[j], StopCondition::after_iterations(20000), rng, route);
      REQUIRE(r.solved());
      CHECK(route.front() == goals[i]);
      CHECK(route.back() == goals[j]);
      require_route_clear(b, v, room, route);
      if (i > 0 || j > 1) CHECK(r.planner_calls <= 1);  // each configuration planned once
    }
  CHECK(planner.roadmap_size() == goals.size());
  planner.clear_roadmap();
  CHECK(planner.roadmap_size() == 0);
}

TEMPLATE_TEST_CASE("the star answers with the straight walk where it is free, and through its edges where not",
                   "[walking][route]", backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  furnish(b);
  const WalkingVolume& v = drchubo_volume();
  RoutePlanner<TestType> planner(b, v, room);
  REQUIRE(planner.params().star_straight_first);
  Rng rng(5);
  std::vector<Pose2> route;
  const Pose2 centre{1.0, 2.5, 0.0};
  // Both west of the crate, nothing between them: the straight walk, no star edge planned.
  const Pose2 a{1.0, 4.2, 0.0}, c{2.5, 4.2, 1.0};
  auto r = planner.plan_via_star(centre, a, c, StopCondition::after_iterations(20000), rng, route);
  REQUIRE(r.solved());
  CHECK(route == std::vector<Pose2>{a, c});
  CHECK(r.planner_calls == 0);
  CHECK(planner.roadmap_size() == 0);
  // Across the crate (x 3.6 to 4.4, y 1.7 to 3.3): through the star, clear of it.
  const Pose2 west{3.0, 2.5, 0.0}, east{5.0, 2.5, 0.0};
  REQUIRE(planner.is_valid(west));
  REQUIRE(planner.is_valid(east));
  r = planner.plan_via_star(centre, west, east, StopCondition::after_iterations(20000), rng, route);
  REQUIRE(r.solved());
  CHECK(route.size() > 2);
  CHECK(r.planner_calls >= 1);
  require_route_clear(b, v, room, route);
}

TEMPLATE_TEST_CASE("a star answer between two stances behind a wall is shortened to the straight walk", "[walking][route]",
                   backends::PrimitiveBackend, backends::FclBackend) {
  TestType b;
  // A wall from the south side to y = 3.4 between the centre (west) and two stances 1.1 m apart
  // (east): the star's path runs round the wall's end to the centre and back. Without random
  // shortcuts (which may or may not find the way back), the waypoint reduction must join them.
  b.add_object("wall", col::Box{Vector3(0.2, 3.4, 2.0)}, at(4.0, 1.7, 1.0));
  RouteParams rp;
  rp.shortcut_attempts = 0;
  rp.star_straight_first = false;  // the star's chain, which shorten() must straighten
  RoutePlanner<TestType> planner(b, drchubo_volume(), room, rp);
  Rng rng(3);
  std::vector<Pose2> route;
  const Pose2 centre{1.0, 1.0, 0.0}, from{6.0, 1.0, 0.0}, to{7.0, 1.5, 0.0};
  const auto r = planner.plan_via_star(centre, from, to, StopCondition::after_iterations(20000), rng, route);
  REQUIRE(r.solved());
  REQUIRE(planner.shorten(route, rng).solved());
  require_route_clear(b, drchubo_volume(), room, route);
  CHECK(route.size() == 2);
  double metres = 0;
  for (std::size_t i = 1; i < route.size(); ++i) metres += std::hypot(route[i].x - route[i - 1].x, route[i].y - route[i - 1].y);
  CHECK(metres < 1.2 * std::hypot(to.x - from.x, to.y - from.y));
}

TEST_CASE("repeated route queries do not allocate after warm-up", "[walking][route]") {
  backends::PrimitiveBackend b;
  furnish(b);
  RoutePlanner<backends::PrimitiveBackend> planner(b, drchubo_volume(), room);
  std::vector<Pose2> route;
  route.reserve(256);
  const auto query = [&] {
    Rng rng(9);
    return planner.plan({1.0, 2.5, 0.0}, {7.0, 2.0, 1.5}, StopCondition::after_iterations(20000), rng, route);
  };
  for (int i = 0; i < 3; ++i) REQUIRE(query().solved());
  const long before = htamp_test::allocations();
  const auto r = query();
  const long after = htamp_test::allocations();
  REQUIRE(r.solved());
  CHECK(after - before == 0);
}

TEST_CASE("footsteps along a planned route stay clear and within the limits", "[walking][route][footsteps]") {
  backends::FclBackend b;
  furnish(b);
  const WalkingVolume& v = drchubo_volume();
  RoutePlanner<backends::FclBackend> planner(b, v, room);
  Rng rng(21);
  std::vector<Pose2> route;
  const Pose2 from{1.0, 2.5, 0.0}, to{7.0, 2.0, 1.5};
  REQUIRE(planner.plan(from, to, StopCondition::after_iterations(20000), rng, route).solved());
  const FootstepParams p = drchubo::footstep_params();
  const auto footprint_clear = [&](Foot foot, const Pose2& sole) {
    const SoleBox sb = sole_box(p, foot);
    const Pose2 c = sole_box_pose(p, foot, sole);
    return !b.shape_hits_world(col::Box{Vector3(2 * sb.hx, 2 * sb.hy, 0.02)}, c.to_isometry(0.011));
  };
  const FootstepResult steps = plan_footsteps(route, p, footprint_clear);
  INFO(steps.failure);
  REQUIRE(steps.ok());
  Footstep prev{steps.steps[0].foot == Foot::left ? Foot::right : Foot::left, {}};
  prev.pose = foot_pose(p, prev.foot, from);
  for (const Footstep& s : steps.steps) {
    CHECK(check_step(p, prev, s).empty());
    CHECK(footprint_clear(s.foot, s.pose));
    // Each sole lies inside the walking volume placed at some route pose: here, the nearest.
    prev = s;
  }
  const Pose2 last = steps.steps.back().pose, expect = foot_pose(p, steps.steps.back().foot, to);
  CHECK(last.x == Approx(expect.x).margin(1e-9));
  CHECK(last.y == Approx(expect.y).margin(1e-9));
}
