// The six action templates' con and eff against the paper's table (section III), on a stub
// geometry with three objects (object 2 far from every motion), one button and two force fields
// wired to it: pressing the button down disables field 0 and enables field 1; releasing it does
// the opposite. Each template is instantiated with fixed arguments and its conditions and effects
// compared, as sets, with the table's.
#include <catch2/catch.hpp>

#include <algorithm>
#include <utility>
#include <vector>

#include "htamp/humanoid/domain.hpp"
#include "htamp/humanoid/records.hpp"

using namespace htamp;
using humanoid::Value;

namespace {

struct StubGeometry {
  humanoid::Records rec;
  std::vector<std::pair<std::size_t, bool>> down{{0, false}, {1, true}}, release{{0, true}, {1, false}};

  humanoid::Records& records() { return rec; }
  std::size_t object_count() const { return 3; }
  std::size_t button_count() const { return 1; }
  std::size_t field_count() const { return 2; }
  // The anytime bound's costs: a walk 2 s, a manipulation 3 s.
  double route_seconds(const humanoid::Route&) const { return 2.0; }
  double manipulation_seconds(const humanoid::Manipulation&) const { return 3.0; }
  bool may_touch(const humanoid::Manipulation&, std::size_t object) const { return object != 2; }
  const std::vector<std::pair<std::size_t, bool>>& fields_set_by(std::size_t, bool is_down) const {
    return is_down ? down : release;
  }
};

using Domain = humanoid::HumanoidDomain<StubGeometry>;
using Cond = task::ConditionSpec<Value>;
using Eff = task::AssignmentSpec<Value>;

task::ActionBody<Value> instantiate(const Domain& d, task::TemplateId t, const std::vector<Value>& args) {
  task::ActionBody<Value> body;
  d.templates()[t].instantiate(args, body);
  return body;
}

bool same_conditions(std::vector<Cond> a, std::vector<Cond> b) {
  return a.size() == b.size() && std::is_permutation(a.begin(), a.end(), b.begin());
}
bool same_effects(const std::vector<Eff>& a, const std::vector<Eff>& b) {
  return a.size() == b.size() && std::is_permutation(a.begin(), a.end(), b.begin(), [](const Eff& x, const Eff& y) {
           return x.var == y.var && x.value == y.value;
         });
}

}  // namespace

TEST_CASE("each action template's con and eff are the paper's (section III)", "[humanoid][domain]") {
  StubGeometry geo;
  // Records the arguments point at: stances 0 and 1, a route crossing field 1, a manipulation
  // passing through field 0.
  geo.rec.stances = {{Pose2{}}, {Pose2{1, 0, 0}}};
  geo.rec.routes.push_back({});
  geo.rec.routes[0].fields_crossed = {1};
  geo.rec.manipulations.push_back({});
  geo.rec.manipulations[0].fields_hit = {0};
  const Domain d(geo);
  const Value q = Value::stance(0), q2 = Value::stance(1), j = Value::object(0), gamma = Value::grasp(4),
              p = Value::pose(7), m = Value::manipulation(0), tau = Value::route(0), k = Value::button(0);
  const Value off = Value::flag(false), on = Value::flag(true);
  const auto clear = [&](std::size_t i) { return Cond::satisfies(d.o(i), humanoid::test_clear_of_motion, {m}); };
  REQUIRE(d.templates().size() == 6);

  SECTION("Move(q, q', tau): con r = q, h = None, crossed fields off; eff r = q'") {
    const auto body = instantiate(d, humanoid::move_template, {q, q2, tau});
    CHECK(same_conditions(body.con, {Cond::equals(Domain::r, q), Cond::is_none(Domain::h), Cond::equals(d.f(1), off)}));
    CHECK(same_effects(body.eff, {{Domain::r, q2}}));
    CHECK(body.bound_cost == 2.0);  // the walk's seconds, not the search's unit cost
    CHECK(body.cost == 1.0);
  }
  SECTION("MoveHolding(q, q', j, gamma, tau): con r = q, h = j, g = gamma, crossed fields off; eff r = q'") {
    const auto body = instantiate(d, humanoid::move_holding_template, {q, q2, j, gamma, tau});
    CHECK(same_conditions(body.con, {Cond::equals(Domain::r, q), Cond::equals(Domain::h, j), Cond::equals(Domain::g, gamma),
                                     Cond::equals(d.f(1), off)}));
    CHECK(same_effects(body.eff, {{Domain::r, q2}}));
  }
  SECTION("Pick(q, j, gamma, p, m): con r, h, o_j = q, None, p; o_i clear of m for i != j; eff h, g, o_j = j, gamma, None") {
    const auto body = instantiate(d, humanoid::pick_template, {q, j, gamma, p, m});
    CHECK(same_conditions(body.con, {Cond::equals(Domain::r, q), Cond::is_none(Domain::h), Cond::equals(d.o(0), p),
                                     clear(1), Cond::equals(d.f(0), off)}));
    CHECK(same_effects(body.eff, {{Domain::h, j}, {Domain::g, gamma}, {d.o(0), std::nullopt}}));
    CHECK(body.bound_cost == 3.0);  // the manipulation's seconds
  }
  SECTION("Place(q, j, gamma, p, m): con r, h, g = q, j, gamma; o_i clear of m for i != j; eff h, g = None, o_j = p") {
    const auto body = instantiate(d, humanoid::place_template, {q, j, gamma, p, m});
    CHECK(same_conditions(body.con, {Cond::equals(Domain::r, q), Cond::equals(Domain::h, j), Cond::equals(Domain::g, gamma),
                                     clear(1), Cond::equals(d.f(0), off)}));
    CHECK(same_effects(body.eff, {{Domain::h, std::nullopt}, {Domain::g, std::nullopt}, {d.o(0), p}}));
  }
  SECTION("PressDown(q, k, m): con r, h, b_k = q, None, Inactive; o_i clear of m for all i; eff b_k = Active, the wiring") {
    const auto body = instantiate(d, humanoid::press_down_template, {q, k, m});
    CHECK(same_conditions(body.con, {Cond::equals(Domain::r, q), Cond::is_none(Domain::h), Cond::equals(d.b(0), off),
                                     clear(0), clear(1), Cond::equals(d.f(0), off)}));
    CHECK(same_effects(body.eff, {{d.b(0), on}, {d.f(0), off}, {d.f(1), on}}));
  }
  SECTION("PressRelease(q, k, m): con r, h, b_k = q, None, Active; o_i clear of m for all i; eff b_k = Inactive, the wiring") {
    const auto body = instantiate(d, humanoid::press_release_template, {q, k, m});
    CHECK(same_conditions(body.con, {Cond::equals(Domain::r, q), Cond::is_none(Domain::h), Cond::equals(d.b(0), on),
                                     clear(0), clear(1), Cond::equals(d.f(0), off)}));
    CHECK(same_effects(body.eff, {{d.b(0), off}, {d.f(0), on}, {d.f(1), off}}));
  }
}
