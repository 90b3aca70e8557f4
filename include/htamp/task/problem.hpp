#pragma once
// Problem<D>: a domain's data interned for planning (values, tests, templates, initial state, goal),
// the lazy-test cache, and replay_plan, which re-checks a plan from scratch.

#include <algorithm>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "htamp/task/action.hpp"
#include "htamp/task/domain.hpp"
#include "htamp/task/state.hpp"

namespace htamp::task {

/// Counters of the lazy-test cache.
struct TestStats {
  std::size_t evaluations = 0;  ///< calls to the domain's test
  std::size_t cache_hits = 0;
};

template <domain D>
class Problem {
 public:
  using Value = typename D::Value;

  explicit Problem(const D& d)
      : domain_(&d),
        values_([dp = &d](const Value& v) { return static_cast<std::size_t>(dp->hash_value(v)); }),
        variables_(d.variables()),
        templates_(d.templates()) {
    const std::vector<std::optional<Value>> init = d.initial_state();
    HTAMP_CHECK(init.size() == variables_.size(), "initial_state() needs one value per variable");
    std::vector<ValueId> ids;
    ids.reserve(init.size());
    for (const auto& v : init) ids.push_back(values_.intern(v));
    initial_ = State(std::move(ids));
    for (const auto& g : d.goal()) goal_.push_back(condition(g));
    black_.assign(variables_.size(), 0);
    if constexpr (requires { { d.black_variables() } -> std::convertible_to<std::vector<VarId>>; }) {
      for (VarId x : d.black_variables()) {
        HTAMP_CHECK(x < variables_.size(), "black_variables() names a variable that does not exist");
        black_[x] = 1;
      }
    }
    HTAMP_CHECK(normalize(goal_), "the goal asks two different values of one variable");
  }

  const D& domain() const noexcept { return *domain_; }
  const std::vector<std::string>& variables() const noexcept { return variables_; }
  const std::vector<ActionTemplate<Value>>& templates() const noexcept { return templates_; }
  const State& initial_state() const noexcept { return initial_; }
  const std::vector<Condition>& goal() const noexcept { return goal_; }
  /// Per variable: 1 if the domain names it black (requirement 10), the red-black heuristic's
  /// single-valued variables.
  const std::vector<char>& black_variables() const noexcept { return black_; }

  ValueId intern(const std::optional<Value>& v) { return values_.intern(v); }
  const std::optional<Value>& value(ValueId id) const { return values_[id]; }
  const ValueTable<Value>& values() const noexcept { return values_; }

  /// The typed values of a state.
  std::vector<std::optional<Value>> typed(const State& s) const {
    std::vector<std::optional<Value>> out;
    out.reserve(s.size());
    for (ValueId v : s.values()) out.push_back(values_[v]);
    return out;
  }

  /// Interns a typed condition.
  Condition condition(const ConditionSpec<Value>& c) {
    HTAMP_CHECK(c.var < variables_.size(), "condition on an undeclared variable");
    if (!c.is_test()) return {c.var, values_.intern(c.value), no_test};
    std::vector<ValueId> key{c.test};
    for (const auto& a : c.args) key.push_back(values_.intern(a));
    auto [it, inserted] = test_index_.emplace(std::move(key), static_cast<TestId>(tests_.size()));
    if (inserted) tests_.push_back({c.test, c.args});
    return {c.var, none_value, it->second};
  }

  /// The typed form of an interned condition (what samplers receive).
  ConditionSpec<Value> spec(const Condition& c) const {
    if (!c.is_test()) return {c.var, equality_kind, values_[c.value], {}};
    const auto& t = tests_[c.test];
    return {c.var, t.kind, std::nullopt, t.args};
  }

  /// instantiate(template, args): con and eff from the template, interned and normalized.
  ActionInstance instantiate(const ActionSpec<Value>& spec) {
    HTAMP_CHECK(spec.template_id < templates_.size(), "action of an unknown template");
    const auto& tmpl = templates_[spec.template_id];
    HTAMP_CHECK(spec.args.size() == tmpl.parameters.size(),
                "template " + tmpl.name + ": wrong number of arguments");
    ActionBody<Value> body;
    tmpl.instantiate(spec.args, body);
    HTAMP_CHECK(body.cost > 0, "template " + tmpl.name + ": action costs must be > 0");
    ActionInstance a;
    a.template_id = spec.template_id;
    for (const auto& v : spec.args) a.args.push_back(values_.intern(v));
    for (const auto& c : body.con) a.con.push_back(condition(c));
    for (const auto& e : body.eff) {
      HTAMP_CHECK(e.var < variables_.size(), "effect on an undeclared variable");
      a.eff.push_back({e.var, values_.intern(e.value)});
    }
    a.cost = body.cost;
    a.bound_cost = body.bound_cost < 0 ? body.cost : body.bound_cost;
    HTAMP_CHECK(normalize(a.con), "template " + tmpl.name + ": contradictory conditions");
    normalize(a.eff);
    return a;
  }

  /// The typed spec of a primitive instance.
  ActionSpec<Value> spec(const ActionInstance& a) const {
    ActionSpec<Value> s{a.template_id, {}};
    for (ValueId v : a.args) s.args.push_back(*values_[v]);
    return s;
  }

  /// The lazy test: evaluated by the domain once per (test, value), then answered from the cache.
  bool test(TestId t, ValueId v) {
    HTAMP_ASSERT(t < tests_.size());
    const std::uint64_t key = (static_cast<std::uint64_t>(t) << 32) | v;
    if (const auto it = cache_.find(key); it != cache_.end()) {
      ++test_stats_.cache_hits;
      return it->second;
    }
    ++test_stats_.evaluations;
    const bool r = domain_->test(tests_[t].kind, tests_[t].args, values_[v]);
    cache_.emplace(key, r);
    return r;
  }
  /// Drops the cached answers of every test that has one of `args` among its arguments (a refined
  /// action's tests, domain requirement 11), so they are evaluated again.
  void forget_tests_of(const std::vector<ValueId>& args) {
    std::vector<char> stale(tests_.size(), 0);
    bool any = false;
    for (const auto& [key, t] : test_index_)
      for (std::size_t i = 1; i < key.size(); ++i)
        if (std::find(args.begin(), args.end(), key[i]) != args.end()) stale[t] = 1, any = true;
    if (!any) return;
    std::erase_if(cache_, [&](const auto& entry) { return stale[static_cast<TestId>(entry.first >> 32)] != 0; });
  }
  /// A test oracle over this problem's cache.
  auto oracle() {
    return [this](TestId t, ValueId v) { return test(t, v); };
  }

  bool goal_holds(const State& s) {
    auto o = oracle();
    return holds_all(goal_, s, o);
  }

  const TestStats& test_stats() const noexcept { return test_stats_; }

 private:
  struct TestEntry {
    TestKind kind;
    std::vector<Value> args;
  };
  const D* domain_;
  ValueTable<Value> values_;
  std::vector<std::string> variables_;
  std::vector<ActionTemplate<Value>> templates_;
  State initial_;
  std::vector<Condition> goal_;
  std::vector<char> black_;
  std::vector<TestEntry> tests_;
  std::map<std::vector<ValueId>, TestId> test_index_;
  std::unordered_map<std::uint64_t, bool> cache_;  // lookups only
  TestStats test_stats_;
};

/// The outcome of replaying a plan.
template <class Value>
struct ReplayReport {
  bool valid = false;           ///< every step applicable and the goal holds at the end
  bool reaches_goal = false;
  std::size_t failed_step = 0;  ///< first inapplicable step (== plan size if none)
  std::vector<std::vector<std::optional<Value>>> states;  ///< initial state, then after each step
};

/// Re-applies a plan from the initial state with a fresh Problem: each step's con/eff is re-derived
/// from its template and arguments, each test evaluated again. Independent of the planner's caches.
template <domain D>
ReplayReport<typename D::Value> replay_plan(const D& d, const std::vector<ActionSpec<typename D::Value>>& plan) {
  Problem<D> p(d);
  auto oracle = p.oracle();
  ReplayReport<typename D::Value> r;
  State s = p.initial_state();
  r.states.push_back(p.typed(s));
  r.failed_step = plan.size();
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const ActionInstance a = p.instantiate(plan[i]);
    if (!applicable(a, s, oracle)) {
      r.failed_step = i;
      return r;
    }
    s = apply(a, std::move(s));
    r.states.push_back(p.typed(s));
  }
  r.reaches_goal = p.goal_holds(s);
  r.valid = r.reaches_goal;
  return r;
}

}  // namespace htamp::task
