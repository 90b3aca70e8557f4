// The benchmarks' yardsticks of a plan's walks (benchmarks/support/plan_quality.hpp) on rooms
// drawn by hand: the body's route bound against the disc's, where the body is not a disc.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "../../benchmarks/support/plan_quality.hpp"

using htamp::Pose2;
using htamp::Vector2;
using htamp::Vector3;
using htamp::bench::BodyFootprint;
using htamp::bench::BodyRouteBound;

namespace {

// The DRC-HUBO's walking box about its base: 0.33 m ahead, 0.18 m behind, 0.45 m to each side.
const BodyFootprint body{-0.181, 0.325, 0.453};
const double inf = std::numeric_limits<double>::infinity();

htamp::io::Scenario room(double x, double y) {
  htamp::io::Scenario sc;
  sc.name = "hand-drawn";
  sc.room.min = Vector2(0, 0);
  sc.room.max = Vector2(x, y);
  return sc;
}

void wall(htamp::io::Scenario& sc, double x0, double y0, double x1, double y1) {
  sc.obstacles.push_back({"wall", Vector3(x1 - x0, y1 - y0, 2.0), Pose2{0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.0}});
}

}  // namespace

TEST_CASE("The body's route bound: a straight walk in the open is the straight line, to the grid's resolution",
          "[bench][quality]") {
  const auto sc = room(4, 3);
  const BodyRouteBound bound(sc, {}, body);
  const double d = bound.shortest(Pose2{1.0, 1.5, 0.0}, Pose2{3.0, 1.5, 0.0});
  CHECK(d <= 2.0);
  CHECK(d >= 2.0 / 1.0275 - 0.05);
  // Turning on the spot costs nothing, walking does.
  CHECK(bound.shortest(Pose2{2.0, 1.5, 0.0}, Pose2{2.0, 1.5, 3.0}) == Approx(0.0).margin(0.04));
}

TEST_CASE("The body's route bound: a gap the body passes facing across it, where the plan's disc does not pass",
          "[bench][quality]") {
  // A wall across the room at x = 2 with a 0.6 m gap: wider than the body is deep (0.51 m),
  // narrower than it is wide (0.91 m) and than the disc of the plan's box (0.65 m). The body
  // sidesteps through it, its base a little below the gap's middle (it reaches further ahead).
  auto sc = room(4, 3);
  wall(sc, 1.95, 0.0, 2.05, 1.2);
  wall(sc, 1.95, 1.8, 2.05, 3.0);
  const BodyRouteBound bound(sc, {}, body);
  const Pose2 from{1.0, 1.5, 0.0}, to{3.0, 1.5, 0.0};
  const double d = bound.shortest(from, to);
  CHECK(d < inf);
  CHECK(d <= 2.0);
  CHECK(d >= 1.9);
  CHECK(htamp::bench::shortest_disc_route(sc, {}, 0.326, from, to) == inf);
  // A 0.4 m gap passes neither.
  auto narrow = room(4, 3);
  wall(narrow, 1.95, 0.0, 2.05, 1.3);
  wall(narrow, 1.95, 1.7, 2.05, 3.0);
  CHECK(BodyRouteBound(narrow, {}, body).shortest(from, to) == inf);
}

TEST_CASE("The body's route bound: a body in a niche it fits only facing one way goes out to turn round",
          "[bench][quality]") {
  // A niche 0.8 m wide running 1.5 m east from the room's west wall: the body (0.91 m wide) fits
  // in it facing north or south only, so turning from north to south takes it out and back.
  auto sc = room(4, 3);
  wall(sc, 0.0, 1.0, 1.5, 1.1);
  wall(sc, 0.0, 1.9, 1.5, 2.0);
  const BodyRouteBound bound(sc, {}, body);
  const double pi = std::acos(-1.0);
  const Pose2 deep{0.5, 1.5, 0.5 * pi}, turned{0.5, 1.5, -0.5 * pi};
  const double d = bound.shortest(deep, turned);
  // Out past the niche's mouth (x = 1.5) less the body's reach when it turns there, and back.
  CHECK(d > 1.0);
  CHECK(d < 3.0);
  CHECK(htamp::bench::shortest_disc_route(sc, {}, 0.25, deep, turned) == Approx(0.0));
  // Facing east the body does not fit at all: that end is refused.
  CHECK(bound.shortest(deep, Pose2{0.5, 1.5, 0.0}) == inf);
}

TEST_CASE("A plan's walks judged against issue 15's route line: each route counted within or not",
          "[bench][quality]") {
  // Two walks in an open 4 x 3 m room: one straight (the bounds' own length), one that goes
  // 1 m out of its way to come back to its start's side (2.4 m where 1 m does).
  const auto sc = room(4, 3);
  htamp::io::Plan plan;
  plan.walking_geometry.box = std::array<double, 2>{0.651, 0.906};
  const Pose2 a{1.0, 1.5, 0.0}, b{2.0, 1.5, 0.0}, c{2.5, 2.2, 0.0}, d{1.0, 1.5, 0.0};
  htamp::io::MoveAction straight{a, b, {a, b}};
  htamp::io::MoveAction detour{b, d, {b, c, Pose2{c.x, c.y, 3.0}, Pose2{d.x, d.y, 3.0}, d}};
  plan.actions = {straight, detour};
  htamp::walking::FootstepParams p;
  p.max_forward = 0.15, p.max_backward = 0.12, p.max_lateral = 0.025, p.max_turn = 0.2;
  const htamp::bench::WalkQuality q = htamp::bench::walk_quality(sc, plan, p, body);
  CHECK(q.routes == 2);
  CHECK(q.routes_within_disc == 1);
  CHECK(q.routes_within_body == 1);
  CHECK(q.worst_disc_ratio > 1.5);
  CHECK(q.worst_body_ratio > 1.5);
  CHECK(q.walks_after_walks == 1);
}
