// htamp::humanoid::validate_plan on hand-made plans: valid ones pass, each kind of violation is
// found (and only where it is).

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "validate/fixture.hpp"
#include "htamp/io/plan_file.hpp"
#include "htamp/io/scenario_file.hpp"

using namespace htamp;
using namespace validate_test;
using humanoid::Check;
using humanoid::validate_plan;
using humanoid::ValidationReport;

namespace {

std::string listing(const ValidationReport& r) {
  std::string s = r.summary() + "\n";
  for (const auto& v : r.violations) s += "  " + v.describe() + "\n";
  return s;
}

/// Only the checks in `expected` were violated (and each of them was).
void require_only(const ValidationReport& r, std::initializer_list<Check> expected) {
  INFO(listing(r));
  for (Check c : expected) CHECK(r.has(c));
  for (const auto& v : r.violations) {
    const bool wanted = std::find(expected.begin(), expected.end(), v.check) != expected.end();
    CHECK(wanted);
  }
  CHECK_FALSE(r.valid());
}

io::BodyConfiguration& config(io::Plan& p, std::size_t action, bool approach, std::size_t k) {
  auto& a = p.actions[action];
  if (auto* x = std::get_if<io::PickAction>(&a)) return (approach ? x->approach : x->depart)[k];
  auto& y = std::get<io::PlaceAction>(a);
  return (approach ? y.approach : y.depart)[k];
}

std::size_t joint_column(const io::Plan& p, const std::string& name) {
  return static_cast<std::size_t>(std::find(p.joint_names.begin(), p.joint_names.end(), name) - p.joint_names.begin());
}

}  // namespace

TEST_CASE("valid plans pass", "[validate]") {
  const io::Scenario s = room_scenario();
  SECTION("empty plan: the start already meets the goal") {
    const auto r = validate_bench(s, empty_plan(s));
    INFO(listing(r));
    CHECK(r.valid());
  }
  SECTION("two moves with footsteps") {
    const io::Plan p = move_plan(s);
    REQUIRE(p.footsteps.size() >= 4);
    const auto r = validate_bench(s, p);
    INFO(listing(r));
    CHECK(r.valid());
    CHECK(r.route_poses > 20);
    CHECK(r.footsteps == p.footsteps.size());
  }
  SECTION("pick and place with arm-IK configurations") {
    const io::Plan p = pick_place_plan(s);
    const auto r = validate_bench(s, p);
    INFO(listing(r));
    CHECK(r.valid());
    CHECK(r.configurations > 40);
  }
  SECTION("a circular walking geometry") {
    io::Plan p = move_plan(s);
    p.walking_geometry = {};
    p.walking_geometry.radius = 0.3;
    const auto r = validate_bench(s, p);
    INFO(listing(r));
    CHECK(r.valid());
  }
  SECTION("move, then pick and place, through the plan file and back") {
    io::Plan p = move_plan(s);
    const io::Plan pp = pick_place_plan(s);
    for (const auto& a : pp.actions) p.actions.push_back(a);
    p.final_state = pp.final_state;
    const io::Plan q = io::parse_plan(io::write_plan(p), "<memory>");
    const auto r = validate_bench(s, q);
    INFO(listing(r));
    CHECK(r.valid());
  }
}

TEST_CASE("unsolved plans are reports only", "[validate]") {
  const io::Scenario s = room_scenario();
  io::Plan p = empty_plan(s);
  p.solved = false;
  p.reason = "timeout";
  const auto r = validate_bench(s, p);
  CHECK_FALSE(r.solved);
  CHECK_FALSE(r.valid());
  CHECK(r.summary() == "plan not solved: timeout");
}

TEST_CASE("plan header: scenario name, joint names", "[validate]") {
  const io::Scenario s = room_scenario();
  SECTION("another scenario") {
    io::Plan p = empty_plan(s);
    p.scenario = "blocks";
    require_only(validate_bench(s, p), {Check::scenario_name});
  }
  SECTION("unknown joint name") {
    io::Plan p = pick_place_plan(s);
    p.joint_names[joint_column(p, "NKY")] = "NECK_YAW";
    // NKY is 0 in every configuration: the ignored column changes nothing else.
    require_only(validate_bench(s, p), {Check::joint_names});
  }
  SECTION("a joint name spelled like a frame") {
    io::Plan p = empty_plan(s);
    p.joint_names.push_back("Body_TSY");
    require_only(validate_bench(s, p), {Check::joint_names});
  }
}

TEST_CASE("routes and footsteps", "[validate]") {
  const io::Scenario s = room_scenario();
  SECTION("route through the wall") {
    io::Plan p = empty_plan(s);
    add_move(p, {{0, 0, 0}, {-1.1, 0, 0}});
    const auto r = validate_bench(s, p);
    INFO(listing(r));
    CHECK(r.has(Check::route_collision));
    CHECK(r.has(Check::footstep_collision));  // the feet walk through it too
    CHECK(r.violations.front().describe().find("obstacle wall") != std::string::npos);
  }
  SECTION("route leaves the room") {
    io::Plan p = empty_plan(s);
    add_move(p, {{0, 0, 0}, {0, -0.4, 0}, {0, 0, 0}});
    // The walking box reaches y = -0.7 there, the feet y = -0.57: a room ending at y = -0.6.
    io::Scenario small = s;
    small.room.min.y() = -0.6;
    const auto r = validate_bench(small, p);
    require_only(r, {Check::route_room});
  }
  SECTION("route through an enabled force field") {
    io::Plan p = empty_plan(s);
    add_move(p, {{0, 0, 0}, {0, 0.6, 0}, {0, 0, 0}});
    require_only(validate_bench(s, p), {Check::route_collision});
    io::Scenario off = s;
    off.force_fields[0].enabled = false;
    io::Plan q = p;
    q.final_state.force_fields["field"] = false;
    off.goal.force_fields.clear();
    const auto r = validate_bench(off, q);
    INFO(listing(r));
    CHECK(r.valid());
  }
  SECTION("footstep in the wall") {
    io::Plan p = move_plan(s);
    // Put the second footstep into the wall, keeping its foot: the step is also too long.
    p.footsteps[1].pose = {-0.7, p.footsteps[1].pose.y, 0.0};
    const auto r = validate_bench(s, p);
    INFO(listing(r));
    CHECK(r.has(Check::footstep_collision));
    CHECK(r.has(Check::footstep_step));
    CHECK_FALSE(r.has(Check::route_collision));
  }
  SECTION("feet that do not alternate, missing footsteps, not squared up") {
    io::Plan p = move_plan(s);
    p.footsteps[1].foot = p.footsteps[0].foot;
    CHECK(validate_bench(s, p).has(Check::footstep_sequence));
    io::Plan q = move_plan(s);
    q.footsteps.erase(std::remove_if(q.footsteps.begin(), q.footsteps.end(), [](const io::Footstep& f) { return f.action == 1; }),
                      q.footsteps.end());
    require_only(validate_bench(s, q), {Check::footstep_sequence});
    io::Plan u = move_plan(s);
    std::size_t last = 0;
    for (std::size_t k = 0; k < u.footsteps.size(); ++k)
      if (u.footsteps[k].action == 0) last = k;
    u.footsteps.erase(u.footsteps.begin() + static_cast<std::ptrdiff_t>(last));
    require_only(validate_bench(s, u), {Check::footstep_squared_up});
  }
  SECTION("route ends that do not meet") {
    io::Plan p = move_plan(s);
    std::get<io::MoveAction>(p.actions[1]).from = {-0.25, 0, 0};
    CHECK(validate_bench(s, p).has(Check::route_endpoints));
  }
}

TEST_CASE("standing configurations", "[validate]") {
  const io::Scenario s = room_scenario();
  const Robot& rb = robot();
  SECTION("out of joint limits") {
    io::Plan p = pick_place_plan(s);
    const std::size_t c = joint_column(p, "NKY");
    const double hi = rb.model.upper_limits()[rb.model.idx_q("NKY")];
    // Every approach configuration of the pick over the limit by 0.05 rad: no gap inside it,
    // but the jump in and out of it is one.
    auto& a = std::get<io::PickAction>(p.actions[0]);
    for (auto& q : a.approach) q.joints[c] = hi + 0.05;
    for (auto& q : a.depart) q.joints[c] = hi + 0.05;
    auto& b = std::get<io::PlaceAction>(p.actions[1]);
    for (auto& q : b.approach) q.joints[c] = hi + 0.05;
    for (auto& q : b.depart) q.joints[c] = hi + 0.05;
    const auto r = validate_bench(s, p);
    require_only(r, {Check::joint_limits, Check::configuration_gap});
    CHECK(r.count(Check::joint_limits) == 4);  // one per trajectory, aggregated
  }
  SECTION("soles off the stance") {
    io::Plan p = pick_place_plan(s);
    // The whole robot 5 mm to the left in the place's trajectories: soles flat, but not at the stance.
    auto& b = std::get<io::PlaceAction>(p.actions[1]);
    for (auto* t : {&b.approach, &b.depart})
      for (auto& q : *t) q.base[1] += 0.005;
    // The object pose moves with the hand; keep the place consistent with it.
    b.object_pose[1] += 0.005;
    p.final_state.objects["block"].pose[1] += 0.005;
    const auto r = validate_bench(s, p);
    require_only(r, {Check::sole_pose});
  }
  SECTION("soles off the floor") {
    io::Plan p = pick_place_plan(s);
    config(p, 0, true, 3).base[2] += 0.001;
    const auto r = validate_bench(s, p);
    require_only(r, {Check::sole_pose});
    CHECK(r.violations.front().where == "approach[3]");
  }
  SECTION("unbalanced") {
    // Pelvis 0.2 m ahead of the feet, legs by the analytic leg IK: soles stay put, the CoM leaves
    // the polygon.
    VectorX q = rb.walk_ready;
    q[0] += 0.2;
    kin::Data d(rb.model);
    kin::forward_kinematics(rb.model, d, rb.walk_ready);
    for (drchubo::Side side : {drchubo::Side::left, drchubo::Side::right}) {
      const drchubo::LegIk leg(drchubo::leg_chain(rb.model, side));
      const Isometry3 sole = d.world_T_frame[static_cast<std::size_t>(rb.model.frame_id(drchubo::sole_frame(side)))];
      Isometry3 pelvis = Isometry3::Identity();
      pelvis.translation() = q.head<3>();
      drchubo::LegIk::Configuration seed, sol;
      const auto names = drchubo::leg_joint_names(side);
      for (int i = 0; i < 6; ++i) seed[i] = q[rb.model.idx_q(names[static_cast<std::size_t>(i)])];
      REQUIRE(leg.solve_nearest(pelvis.inverse() * sole, seed, sol));
      for (int i = 0; i < 6; ++i) q[rb.model.idx_q(names[static_cast<std::size_t>(i)])] = sol[i];
    }
    io::Plan p = empty_plan(s);
    io::PressDownAction press;
    press.button = "switch";
    press.stance = s.robot.start;
    press.trajectory = {rb.entry(q)};
    p.actions.push_back(press);
    p.final_state.buttons["switch"] = io::ButtonState::Active;
    p.final_state.force_fields["field"] = false;
    io::Scenario sc = s;
    sc.goal.force_fields.clear();
    const auto r = validate_bench(sc, p);
    INFO(listing(r));
    CHECK(r.has(Check::balance));
    CHECK_FALSE(r.has(Check::sole_pose));
    CHECK(r.has(Check::press));  // the button is far away
  }
  SECTION("a jump between configurations") {
    io::Plan p = pick_place_plan(s);
    auto& a = std::get<io::PickAction>(p.actions[0]);
    a.approach.erase(a.approach.begin() + 1, a.approach.end() - 1);
    require_only(validate_bench(s, p), {Check::configuration_gap});
  }
  SECTION("the arm in the table") {
    io::Plan p = pick_place_plan(s);
    io::Scenario high = s;
    high.tables[0].size.z() += 0.08;  // the top is now 1 cm below the palm
    const auto r = validate_bench(high, p);
    INFO(listing(r));
    CHECK(r.has(Check::world_collision));
  }
}

TEST_CASE("pick and place", "[validate]") {
  const io::Scenario s = room_scenario();
  SECTION("hand not at hand_pose") {
    io::Plan p = pick_place_plan(s);
    auto& a = std::get<io::PickAction>(p.actions[0]);
    a.hand_pose[0] += 0.01;
    a.grasp[2] += 0.0;  // hand_pose * grasp is now off the block too
    require_only(validate_bench(s, p), {Check::hand_pose, Check::grasp_object});
  }
  SECTION("placed overhanging the table") {
    // The same plan on a table that ends under the place.
    io::Plan p = pick_place_plan(s);
    io::Scenario narrow = s;
    // Table A spans y in [-0.2, 0.6]; the place puts the block at y = 0.3095 +- 0.025.
    narrow.tables[0].size.y() = 0.6;  // y in [-0.1, 0.5]
    narrow.tables[0].pose.y = 0.2;
    narrow.objects[0].at.y = 0.0295;
    const auto r0 = validate_bench(narrow, p);
    INFO(listing(r0));
    CHECK(r0.valid());
    narrow.tables[0].size.y() = 0.25;  // y in [0.05, 0.30]: the place overhangs by 0.0345
    narrow.tables[0].pose.y = 0.175;
    narrow.objects[0].at.y = 0.2295 - 0.175;
    const auto r = validate_bench(narrow, p);
    INFO(listing(r));
    CHECK(r.has(Check::place_support));
  }
  SECTION("placed onto another block") {
    io::Scenario two = s;
    two.objects.push_back({"other", Vector3(0.05, 0.05, 0.12), "A", {0.49 - 0.65, 0.3095 - 0.03 - 0.2, 0.0}, "red"});
    io::Plan p = pick_place_plan(two);
    const auto r = validate_bench(two, p);
    INFO(listing(r));
    CHECK(r.has(Check::place_overlap));
  }
  SECTION("a move that does not end at the next action's stance") {
    io::Plan p = empty_plan(s);
    add_move(p, {{0, 0, 0}, {-0.2, 0, 0}});
    const io::Plan pp = pick_place_plan(s);
    for (const auto& a : pp.actions) p.actions.push_back(a);
    p.final_state = pp.final_state;
    const auto r = validate_bench(s, p);
    require_only(r, {Check::stance});
    CHECK(r.violations.front().amount == Approx(0.2));
  }
  SECTION("place what is not held, pick while holding") {
    io::Plan p = pick_place_plan(s);
    std::swap(p.actions[0], p.actions[1]);
    CHECK(validate_bench(s, p).has(Check::action_sequence));
    io::Plan q = pick_place_plan(s);
    q.actions.insert(q.actions.begin() + 1, q.actions[0]);  // picks it again while holding it
    CHECK(validate_bench(s, q).has(Check::action_sequence));
  }
}

TEST_CASE("press", "[validate]") {
  io::Scenario s = room_scenario();
  s.goal.force_fields.clear();
  // The press point where the palm reaches with the walk-ready orientation, over table A, clear of the block.
  Isometry3 palm = robot().palm(robot().walk_ready);
  palm.translation() = grasp_palm_position() + Vector3(0, 0.16, 0);
  s.buttons[0].position = palm.translation();
  VectorX q;
  io::Trajectory there = reach(palm, q);
  io::Trajectory back = reversed(there);
  there.insert(there.end(), back.begin() + 1, back.end());
  io::Plan p = empty_plan(s);
  p.actions.push_back(io::PressDownAction{"switch", s.robot.start, there});
  p.final_state.buttons["switch"] = io::ButtonState::Active;
  p.final_state.force_fields["field"] = false;
  SECTION("valid: the palm reaches the press point, the field goes off") {
    const auto r = validate_bench(s, p);
    INFO(listing(r));
    CHECK(r.valid());
  }
  SECTION("the button 3 cm further on") {
    s.buttons[0].position.x() += 0.03;
    const auto r = validate_bench(s, p);
    require_only(r, {Check::press});
    CHECK(r.violations.front().amount == Approx(0.03).margin(1e-3));
  }
  SECTION("the field's state after the press is checked against final_state and goal") {
    p.final_state.force_fields["field"] = true;
    require_only(validate_bench(s, p), {Check::final_state});
    p.final_state.force_fields["field"] = false;
    s.goal.force_fields["field"] = true;
    require_only(validate_bench(s, p), {Check::goal});
  }
}

TEST_CASE("final state and goal", "[validate]") {
  const io::Scenario s = room_scenario();
  SECTION("goal unmet") {
    io::Scenario g = s;
    g.goal.objects["block"] = "B";
    require_only(validate_bench(g, pick_place_plan(g)), {Check::goal});
    io::Scenario home = s;
    home.goal.robot_at_start = true;
    io::Plan p = empty_plan(home);
    add_move(p, {{0, 0, 0}, {-0.2, 0, 0}});
    require_only(validate_bench(home, p), {Check::goal});
    io::Scenario field = s;
    field.goal.force_fields["field"] = false;
    require_only(validate_bench(field, empty_plan(field)), {Check::goal});
  }
  SECTION("wrong final_state") {
    io::Plan p = pick_place_plan(s);
    p.final_state.objects["block"].pose[0] += 0.01;
    require_only(validate_bench(s, p), {Check::final_state});
    io::Plan q = move_plan(s);
    q.final_state.robot.x += 0.1;
    require_only(validate_bench(s, q), {Check::final_state});
    io::Plan u = empty_plan(s);
    u.final_state.buttons["switch"] = io::ButtonState::Active;
    require_only(validate_bench(s, u), {Check::final_state});
    io::Plan v = empty_plan(s);
    v.final_state.objects.erase("block");
    require_only(validate_bench(s, v), {Check::final_state});
  }
}

// ---- plan files under tests/data/plans ----------------------------------------------------------

namespace {
const std::string plans_dir = std::string(HTAMP_TEST_DATA_DIR) + "/plans";
}

// Writes the data files from the fixture (run by hand: test_validate "[.generate]").
TEST_CASE("generate the plan files", "[.generate]") {
  const io::Scenario s = room_scenario();
  std::filesystem::create_directories(plans_dir);
  {
    std::ofstream out(plans_dir + "/room.json");
    out << io::write_scenario(s);
  }
  io::Plan p = move_plan(s);
  const io::Plan pp = pick_place_plan(s);
  for (const auto& a : pp.actions) p.actions.push_back(a);
  p.final_state = pp.final_state;
  io::save_plan(p, plans_dir + "/valid_move_pick_place.json");
  io::Plan wall = empty_plan(s);
  add_move(wall, {{0, 0, 0}, {-1.1, 0, 0}});
  io::save_plan(wall, plans_dir + "/invalid_route_through_wall.json");
  io::Plan unsolved = empty_plan(s);
  unsolved.solved = false;
  unsolved.reason = "timeout";
  io::save_plan(unsolved, plans_dir + "/unsolved_timeout.json");
}

TEST_CASE("plan files", "[validate][files]") {
  const io::Scenario s = io::load_scenario(plans_dir + "/room.json");
  const auto valid = validate_bench(s, io::load_plan(plans_dir + "/valid_move_pick_place.json"));
  INFO(listing(valid));
  CHECK(valid.valid());
  const auto wall = validate_bench(s, io::load_plan(plans_dir + "/invalid_route_through_wall.json"));
  CHECK(wall.has(Check::route_collision));
  const auto unsolved = validate_bench(s, io::load_plan(plans_dir + "/unsolved_timeout.json"));
  CHECK_FALSE(unsolved.solved);
  CHECK(unsolved.reason == "timeout");
}
