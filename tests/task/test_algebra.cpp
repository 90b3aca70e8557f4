// The action-template algebra and the relaxed-reachability heuristics, against hand-computed cases.
#include <catch2/catch.hpp>
#include <atomic>

#include "htamp/task/task.hpp"
#include "task/toy_domains.hpp"

using namespace htamp::task;

namespace {

ActionInstance make(std::vector<Condition> con, std::vector<Assignment> eff, TemplateId t = 0) {
  ActionInstance a;
  a.template_id = t;
  a.con = std::move(con);
  a.eff = std::move(eff);
  REQUIRE(normalize(a.con));
  normalize(a.eff);
  return a;
}
Condition eq(VarId x, ValueId v) { return {x, v, no_test}; }
// Test 7: "the value id is even".
auto even_oracle = [](TestId t, ValueId v) { return t == 7 && v % 2 == 0; };

}  // namespace

TEST_CASE("ValueTable interns in first-seen order with None as 0", "[task][state]") {
  ValueTable<double> t([](const double& d) { return std::hash<double>{}(d); });
  CHECK(t.intern(std::optional<double>{}) == none_value);
  const ValueId a = t.intern(2.5), b = t.intern(-1.0);
  CHECK(a == 1);
  CHECK(b == 2);
  CHECK(t.intern(2.5) == a);
  CHECK(*t[b] == -1.0);
  CHECK(!t[none_value].has_value());
  CHECK(t.find(3.0) == std::nullopt);
}

TEST_CASE("States are values: copy, compare, hash", "[task][state]") {
  State s({1, 0, 3});
  State t = s;
  CHECK(s == t);
  CHECK(s.hash() == t.hash());
  t.set(1, 2);
  CHECK(s != t);
  CHECK(s < t);
  CHECK(s[2] == 3);
}

TEST_CASE("applicable and apply", "[task][algebra]") {
  const ActionInstance a = make({eq(0, 1), {1, none_value, 7}}, {{0, 2}, {1, 3}});
  State s({1, 4, 5});
  CHECK(applicable(a, s, even_oracle));
  s.set(1, 5);  // odd: the test fails
  CHECK_FALSE(applicable(a, s, even_oracle));
  const State t = apply(a, State({1, 4, 5}));
  CHECK(t == State({2, 3, 5}));
}

TEST_CASE("regress a condition set through an action (hand-computed)", "[task][algebra]") {
  // a: con x0 = 1; eff x0 := 2, x1 := 3.
  const ActionInstance a = make({eq(0, 1)}, {{0, 2}, {1, 3}});
  // {x1 = 3, x2 = 5} through a: x1 = 3 is achieved, x2 = 5 untouched, plus con(a).
  auto r = regress({eq(1, 3), eq(2, 5)}, a, even_oracle);
  REQUIRE(r);
  CHECK(*r == std::vector<Condition>{eq(0, 1), eq(2, 5)});
  // a assigns x1 := 3, so x1 = 4 can never hold after a.
  CHECK_FALSE(regress({eq(1, 4)}, a, even_oracle));
  // A test on an assigned variable is decided by the assigned value: 3 is odd, 2 is even.
  CHECK_FALSE(regress({{1, none_value, 7}}, a, even_oracle));
  auto r2 = regress({{0, none_value, 7}}, a, even_oracle);
  REQUIRE(r2);
  CHECK(*r2 == std::vector<Condition>{eq(0, 1)});
  // Contradiction between con(a) and an untouched... x0 is assigned, so a condition x0 = 9 fails.
  CHECK_FALSE(regress({eq(0, 9)}, a, even_oracle));
}

TEST_CASE("compose two instances into a macro (hand-computed)", "[task][algebra]") {
  const ActionInstance a = make({eq(0, 1)}, {{0, 2}, {1, 3}}, 4);
  const ActionInstance b = make({eq(0, 2), eq(2, 5)}, {{2, 6}, {1, 8}}, 5);
  auto m = compose(a, b, even_oracle);
  REQUIRE(m);
  CHECK(m->is_macro());
  CHECK(m->con == std::vector<Condition>{eq(0, 1), eq(2, 5)});
  CHECK(m->eff == std::vector<Assignment>{{0, 2}, {1, 8}, {2, 6}});
  CHECK(m->cost == 2.0);
  REQUIRE(m->steps.size() == 2);
  CHECK(m->steps[0].template_id == 4);
  CHECK(m->steps[1].template_id == 5);
  // The macro does what a then b does.
  const State s({1, 0, 5});
  CHECK(applicable(*m, s, even_oracle));
  CHECK(apply(*m, s) == apply(b, apply(a, s)));
  // b then a: a needs x0 = 1, b needs x0 = 2 and does not assign x0: contradictory.
  CHECK_FALSE(compose(b, a, even_oracle));
  // Nested macros flatten into primitive steps.
  const ActionInstance c = make({eq(2, 6)}, {{2, 7}}, 6);
  auto m3 = compose(*m, c, even_oracle);
  REQUIRE(m3);
  CHECK(m3->steps.size() == 3);
  CHECK(m3->primitives().size() == 3);
}

TEST_CASE("Problem interns templates, conditions and caches lazy tests", "[task][problem]") {
  const toy::LineWorld w = toy::LineWorld::pick_place(2);
  Problem<toy::LineWorld> p(w);
  CHECK(p.variables().size() == 4);
  CHECK(p.goal().size() == 2);
  const ActionInstance place =
      p.instantiate({toy::LineWorld::place, {toy::LineWorld::Value(0), toy::LineWorld::Value(3.2)}});
  // con: r = 3.2, h = 0, o1 in cfree(3.2); eff: h := None, o0 := 3.2.
  CHECK(place.con.size() == 3);
  CHECK(place.eff.size() == 2);
  const State s = p.initial_state();  // o1 at 3.0: within 2 * radius of 3.2
  const Condition* test = nullptr;
  for (const auto& c : place.con)
    if (c.is_test()) test = &c;
  REQUIRE(test);
  CHECK_FALSE(p.test(test->test, s[test->var]));
  CHECK_FALSE(p.test(test->test, s[test->var]));
  CHECK(p.test_stats().evaluations == 1);
  CHECK(p.test_stats().cache_hits == 1);
  // Interning the same test twice gives the same id.
  const ActionInstance again =
      p.instantiate({toy::LineWorld::place, {toy::LineWorld::Value(0), toy::LineWorld::Value(3.2)}});
  CHECK(again.con == place.con);
}

TEST_CASE("h_add, h_max, h_FF and helpful actions on a 2-block world (hand-computed)", "[task][heuristic]") {
  using W = toy::BlocksWorld;
  const W w = W::reverse_tower(2);  // 0 on 1 on table; goal: 0 on table, 1 on 0
  Problem<W> p(w);
  ReachabilityGraph<W> g(p);
  auto add = [&](TemplateId t, std::vector<int> args) { return g.add_action(p.instantiate({t, std::move(args)})).first; };
  const ActionId unstack01 = add(W::unstack, {0, 1});
  const ActionId putdown0 = add(W::putdown, {0});
  const ActionId pickup1 = add(W::pickup, {1});
  const ActionId stack10 = add(W::stack, {1, 0});
  add(W::stack, {0, 1});  // irrelevant
  const State s = p.initial_state();

  // unstack(0,1) @1; putdown(0) @2; pickup(1) = (0 + 0 + 1) + 1 = 2; stack(1,0) = 2 + 0 + 1 = 3.
  const RelaxedResult add_r = relaxed_reachability(g, p, s, HeuristicKind::Add);
  REQUIRE(add_r.goal_reachable);
  CHECK(add_r.goal_cost == 5.0);  // pos0 = table (2) + pos1 = 0 (3)
  const RelaxedResult max_r = relaxed_reachability(g, p, s, HeuristicKind::Max);
  CHECK(max_r.goal_cost == 3.0);
  const RelaxedResult ff = relaxed_reachability(g, p, s, HeuristicKind::FF);
  CHECK(ff.h_ff == 4.0);
  CHECK(ff.relaxed_plan.size() == 4);
  CHECK(ff.relaxed_plan.front() == unstack01);
  for (ActionId a : {putdown0, pickup1, stack10})
    CHECK(std::find(ff.relaxed_plan.begin(), ff.relaxed_plan.end(), a) != ff.relaxed_plan.end());
  CHECK(ff.applicable == std::vector<ActionId>{unstack01});
  // Without stack(1,0) the goal is relaxed-unreachable.
  ReachabilityGraph<W> g2(p);
  g2.add_action(p.instantiate({W::unstack, {0, 1}}));
  g2.add_action(p.instantiate({W::putdown, {0}}));
  CHECK_FALSE(relaxed_reachability(g2, p, s, HeuristicKind::FF).goal_reachable);
}

TEST_CASE("relaxed reachability polls the stop condition: a cancel ends a long pass", "[task][heuristic][stop]") {
  using W = toy::BlocksWorld;
  const W w = W::reverse_tower(12);
  Problem<W> p(w);
  ReachabilityGraph<W> g(p);
  for (int i = 0; i < 12; ++i) {
    g.add_action(p.instantiate({W::pickup, {i}}));
    g.add_action(p.instantiate({W::putdown, {i}}));
    for (int j = 0; j < 12; ++j)
      if (i != j) {
        g.add_action(p.instantiate({W::stack, {i, j}}));
        g.add_action(p.instantiate({W::unstack, {i, j}}));
      }
  }
  const State s = p.initial_state();
  REQUIRE(g.conditions().size() >= 256);  // enough steps for the poll to come round
  const RelaxedResult full = relaxed_reachability(g, p, s, HeuristicKind::FF);
  CHECK(full.goal_reachable);
  CHECK_FALSE(full.interrupted);
  std::atomic<bool> cancel{false};
  htamp::StopCondition stop;
  stop.set_cancel_flag(&cancel);
  CHECK_FALSE(relaxed_reachability(g, p, s, HeuristicKind::FF, &stop).interrupted);
  cancel = true;
  const RelaxedResult cut = relaxed_reachability(g, p, s, HeuristicKind::FF, &stop);
  CHECK(cut.interrupted);
  CHECK_FALSE(cut.goal_reachable);
}

TEST_CASE("the graph's flat view matches its actions, and a reused workspace gives a fresh pass's answer",
          "[task][heuristic]") {
  using W = toy::BlocksWorld;
  const W w = W::reverse_tower(4);
  Problem<W> p(w);
  ReachabilityGraph<W> g(p);
  RelaxedWorkspace ws;
  const State s = p.initial_state();
  auto same = [](const RelaxedResult& a, const RelaxedResult& b) {
    return a.goal_reachable == b.goal_reachable && a.goal_cost == b.goal_cost && a.h_ff == b.h_ff &&
           a.relaxed_plan == b.relaxed_plan && a.applicable == b.applicable && a.cond_reached == b.cond_reached &&
           a.cond_cost == b.cond_cost;
  };
  std::size_t passes = 0, reachable = 0;
  for (int i = 0; i < 4; ++i) {
    g.add_action(p.instantiate({W::pickup, {i}}));
    g.add_action(p.instantiate({W::putdown, {i}}));
    for (int j = 0; j < 4; ++j)
      if (i != j) {
        g.add_action(p.instantiate({W::unstack, {i, j}}));
        g.add_action(p.instantiate({W::stack, {j, i}}));
      }
    // The graph grew between passes: the workspace's vectors must not carry the last pass over.
    for (HeuristicKind k : {HeuristicKind::FF, HeuristicKind::Max}) {
      const RelaxedResult fresh = relaxed_reachability(g, p, s, k);
      CHECK(same(relaxed_reachability(g, p, s, k, nullptr, &ws), fresh));
      ++passes;
      reachable += fresh.goal_reachable;
    }
  }
  CHECK(passes == 8);
  CHECK(reachable >= 2);  // the last passes reach the goal: the relaxed plans were compared too

  const auto& acts = g.actions();
  std::size_t first_effect_entries = 0;
  for (std::uint32_t f = 0; f < g.facts().size(); ++f) first_effect_entries += g.first_effect_of(f).size();
  std::size_t with_effects = 0;
  for (ActionId a = 0; a < acts.size(); ++a) {
    const auto flat = g.flat_conditions(a);
    CHECK(std::vector<CondId>(flat.begin(), flat.end()) == g.action_conditions(a));
    const auto eff = g.effect_facts(a);
    REQUIRE(eff.size() == acts[a].eff.size());
    for (std::size_t k = 0; k < eff.size(); ++k) {
      CHECK(g.facts()[eff[k]].var == acts[a].eff[k].var);
      CHECK(g.facts()[eff[k]].value == acts[a].eff[k].value);
      CHECK(g.find_fact(acts[a].eff[k].var, acts[a].eff[k].value) == eff[k]);
    }
    if (!eff.empty()) {
      ++with_effects;
      const auto& firsts = g.first_effect_of(eff[0]);
      CHECK(std::find(firsts.begin(), firsts.end(), a) != firsts.end());
    }
    CHECK(g.cost(a) == acts[a].cost);
  }
  CHECK(first_effect_entries == with_effects);  // each action under its first effect, once
  // Each equality condition is a fact that knows it.
  for (CondId c = 0; c < g.conditions().size(); ++c) {
    const Condition& cd = g.conditions()[c];
    if (cd.is_test()) continue;
    const std::uint32_t f = g.find_fact(cd.var, cd.value);
    REQUIRE(f != no_id);
    CHECK(g.facts()[f].equality == c);
  }
}
