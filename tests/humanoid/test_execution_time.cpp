// The execution time of a plan: footsteps at the robot's step duration, standing trajectories at
// the URDF's joint velocity limits.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "htamp/humanoid/execution_time.hpp"
#include "htamp/io/plan_file.hpp"
#include "support/drchubo.hpp"

using namespace htamp;

TEST_CASE("a plan's execution time: footsteps at the step duration, trajectories at the velocity limits",
          "[humanoid][execution_time]") {
  const kin::Model& model = test::drchubo_robot().model;
  // Two joints with velocity limits, the second at twice the first's distance.
  std::string a, b;
  double va = 0, vb = 0;
  for (kin::JointId j = 1; j < model.njoints() && b.empty(); ++j) {
    const double v = model.velocity_limits()[model.joint(j).idx_v];
    if (!(v > 0) || !std::isfinite(v)) continue;
    (a.empty() ? a : b) = model.joint(j).name;
    (va == 0 ? va : vb) = v;
  }
  REQUIRE(!b.empty());
  io::Plan plan;
  plan.joint_names = {a, b, "not_a_joint"};
  io::PickAction pick;
  pick.approach = {io::BodyConfiguration{{}, {0.0, 0.0, 5.0}}, io::BodyConfiguration{{}, {0.3, 0.6, 0.0}}};
  pick.depart = {io::BodyConfiguration{{}, {0.3, 0.6, 0.0}}, io::BodyConfiguration{{}, {0.3, 0.0, 0.0}}};
  io::PressDownAction press;
  press.trajectory = {io::BodyConfiguration{{}, {0.0, 0.0, 0.0}}, io::BodyConfiguration{{}, {0.1, 0.0, 0.0}}};
  plan.actions = {pick, io::MoveAction{}, press};
  plan.footsteps.resize(12);

  const humanoid::ExecutionTime t = humanoid::execution_time(plan, model, 0.8);
  CHECK(t.walking_s == Approx(12 * 0.8));
  // Approach: the slower of 0.3 / va and 0.6 / vb; depart: 0.6 / vb; press: 0.1 / va. The unknown
  // column (5 rad) is not timed.
  const double standing = std::max(0.3 / va, 0.6 / vb) + 0.6 / vb + 0.1 / va;
  CHECK(t.standing_s == Approx(standing));
  CHECK(t.total() == Approx(12 * 0.8 + standing));

  SECTION("the plan file keeps the estimate in its stats") {
    io::Plan plan_file;  // the fields are read and written whether or not the plan is solved
    plan_file.scenario = "s";
    plan_file.solved = false;
    plan_file.reason = "timeout";
    plan_file.stats.execution_time_s = t.total();
    plan_file.stats.walking_time_s = t.walking_s;
    plan_file.stats.standing_time_s = t.standing_s;
    const io::Plan back = io::parse_plan(io::write_plan(plan_file), "plan");
    REQUIRE(back.stats.execution_time_s);
    CHECK(*back.stats.execution_time_s == Approx(t.total()));
    CHECK(*back.stats.standing_time_s == Approx(t.standing_s));
    io::Plan without = plan_file;
    without.stats.execution_time_s.reset();
    without.stats.walking_time_s.reset();
    without.stats.standing_time_s.reset();
    CHECK_FALSE(io::parse_plan(io::write_plan(without), "plan").stats.execution_time_s);
  }
}
