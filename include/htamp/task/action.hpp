#pragma once
// The action-template algebra of HBF (Garrett et al. 2015, Sec. III of Grey et al. 2016).
//
// Two layers:
//  - typed specs that a domain writes (ConditionSpec, AssignmentSpec, ActionBody, ActionTemplate),
//    in the domain's own value type;
//  - interned instances the planner works with (Condition, Assignment, ActionInstance), over value
//    ids, with the operations holds / applicable / apply / regress / compose.
// Tests ("o_i in collision-free-poses(tau)", "block in region B") are lazy: the algebra asks a
// test oracle, which the planner backs with a cache so each (test, value) pair is evaluated once.

#include <algorithm>
#include <concepts>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "htamp/task/state.hpp"

namespace htamp::task {

/// The domain's name for a kind of test (its own enumeration); `equality_kind` is reserved.
using TestKind = std::uint32_t;
inline constexpr TestKind equality_kind = 0;
/// An interned test: a test kind together with its argument values.
using TestId = std::uint32_t;
inline constexpr TestId no_test = std::numeric_limits<TestId>::max();
using TemplateId = std::uint32_t;
inline constexpr TemplateId macro_template = std::numeric_limits<TemplateId>::max();

// ---------------------------------------------------------------------------------------------
// Typed specs, written by domains.

/// A condition in the domain's values: `var == value` (value may be None), or a test
/// `test(kind, args, value of var)` that the domain evaluates.
template <class Value>
struct ConditionSpec {
  VarId var = 0;
  TestKind test = equality_kind;
  std::optional<Value> value;  // equality only
  std::vector<Value> args;     // test only

  bool is_test() const noexcept { return test != equality_kind; }

  static ConditionSpec equals(VarId x, Value v) { return {x, equality_kind, std::move(v), {}}; }
  static ConditionSpec is_none(VarId x) { return {x, equality_kind, std::nullopt, {}}; }
  static ConditionSpec satisfies(VarId x, TestKind kind, std::vector<Value> args) {
    HTAMP_CHECK(kind != equality_kind, "test kind 0 is reserved for equality");
    return {x, kind, std::nullopt, std::move(args)};
  }
  friend bool operator==(const ConditionSpec&, const ConditionSpec&) = default;
};

/// An effect in the domain's values: `var := value` (None included).
template <class Value>
struct AssignmentSpec {
  VarId var = 0;
  std::optional<Value> value;
};

/// The con and eff of one action instance, built by a template's `instantiate`.
template <class Value>
struct ActionBody {
  std::vector<ConditionSpec<Value>> con;
  std::vector<AssignmentSpec<Value>> eff;
  double cost = 1.0;
  /// What the anytime search's cost bound (HbfParams::cost_bound) sums along a path, e.g. the
  /// seconds the action takes to carry out; < 0: `cost`. Apart from `cost`, which the heuristics
  /// count, so that a bound on execution time leaves the search's guidance as it is.
  double bound_cost = -1.0;

  ActionBody& require(VarId x, Value v) { con.push_back(ConditionSpec<Value>::equals(x, std::move(v))); return *this; }
  ActionBody& require_none(VarId x) { con.push_back(ConditionSpec<Value>::is_none(x)); return *this; }
  ActionBody& require_test(VarId x, TestKind kind, std::vector<Value> args) {
    con.push_back(ConditionSpec<Value>::satisfies(x, kind, std::move(args)));
    return *this;
  }
  ActionBody& assign(VarId x, Value v) { eff.push_back({x, std::move(v)}); return *this; }
  ActionBody& assign_none(VarId x) { eff.push_back({x, std::nullopt}); return *this; }
};

/// A typed parameter of a template (the type is a label for documentation and printing).
struct Parameter {
  std::string name;
  std::string type;
};

/// An action template: a name, typed parameters, and the map from parameter values to con/eff.
/// `instantiate` must be a pure function of its arguments (the planner may call it again, and
/// plan validation re-derives every step from its template and arguments).
template <class Value>
struct ActionTemplate {
  std::string name;
  std::vector<Parameter> parameters;
  std::function<void(const std::vector<Value>& args, ActionBody<Value>& body)> instantiate;
};

/// A template and its parameter values: what a sampler produces and what a plan step is.
template <class Value>
struct ActionSpec {
  TemplateId template_id = 0;
  std::vector<Value> args;
  friend bool operator==(const ActionSpec&, const ActionSpec&) = default;
};

// ---------------------------------------------------------------------------------------------
// Interned instances and their algebra.

/// `var == value` when `test == no_test`, otherwise "test(value of var)".
struct Condition {
  VarId var = 0;
  ValueId value = none_value;
  TestId test = no_test;

  bool is_test() const noexcept { return test != no_test; }
  friend bool operator==(const Condition&, const Condition&) = default;
  friend auto operator<=>(const Condition&, const Condition&) = default;
};

struct Assignment {
  VarId var = 0;
  ValueId value = none_value;
  friend bool operator==(const Assignment&, const Assignment&) = default;
  friend auto operator<=>(const Assignment&, const Assignment&) = default;
};

/// A ground action: con (conditions on the state), eff (assignments; all else unchanged).
/// A macro (template `macro_template`) also lists the instances it was composed from, in order.
struct ActionInstance {
  TemplateId template_id = 0;
  std::vector<ValueId> args;
  std::vector<Condition> con;  // sorted, unique
  std::vector<Assignment> eff;  // sorted by var, one per var
  double cost = 1.0;
  double bound_cost = 1.0;  ///< ActionBody::bound_cost, resolved
  std::vector<ActionInstance> steps;  // macros only

  bool is_macro() const noexcept { return template_id == macro_template; }
  /// The primitive actions this instance stands for (itself, unless a macro).
  std::vector<const ActionInstance*> primitives() const {
    std::vector<const ActionInstance*> out;
    if (!is_macro()) out.push_back(this);
    for (const auto& s : steps) {
      auto sub = s.primitives();
      out.insert(out.end(), sub.begin(), sub.end());
    }
    return out;
  }
};

/// Anything that answers "does the value with this id pass this test?".
template <class Oracle>
concept test_oracle = requires(Oracle& o, TestId t, ValueId v) {
  { o(t, v) } -> std::convertible_to<bool>;
};

/// Sorts and deduplicates conditions. Returns false if two equalities disagree on one variable,
/// which no state can satisfy.
inline bool normalize(std::vector<Condition>& cs) {
  std::sort(cs.begin(), cs.end());
  cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
  for (std::size_t i = 1; i < cs.size(); ++i)
    if (!cs[i].is_test() && !cs[i - 1].is_test() && cs[i].var == cs[i - 1].var) return false;
  return true;
}

/// Sorts assignments by variable; a later assignment to the same variable wins.
inline void normalize(std::vector<Assignment>& es) {
  std::stable_sort(es.begin(), es.end(), [](const Assignment& a, const Assignment& b) { return a.var < b.var; });
  std::vector<Assignment> out;
  for (const auto& e : es) {
    if (!out.empty() && out.back().var == e.var) out.back() = e;
    else out.push_back(e);
  }
  es = std::move(out);
}

/// Whether the value `v` of the condition's variable satisfies it.
template <test_oracle Oracle>
bool holds_for_value(const Condition& c, ValueId v, Oracle& oracle) {
  return c.is_test() ? static_cast<bool>(oracle(c.test, v)) : v == c.value;
}

template <test_oracle Oracle>
bool holds(const Condition& c, const State& s, Oracle& oracle) {
  return holds_for_value(c, s[c.var], oracle);
}

template <test_oracle Oracle>
bool holds_all(const std::vector<Condition>& cs, const State& s, Oracle& oracle) {
  for (const auto& c : cs)
    if (!holds(c, s, oracle)) return false;
  return true;
}

/// applicable(a, s): every condition of con(a) holds in s.
template <test_oracle Oracle>
bool applicable(const ActionInstance& a, const State& s, Oracle& oracle) {
  return holds_all(a.con, s, oracle);
}

/// apply(a, s): s with eff(a) assigned, all other variables unchanged. Does not check con(a).
inline State apply(const ActionInstance& a, State s) {
  for (const auto& e : a.eff) s.set(e.var, e.value);
  return s;
}

/// The value eff(a) assigns to x, if any.
inline std::optional<ValueId> assigned_value(const ActionInstance& a, VarId x) {
  for (const auto& e : a.eff)
    if (e.var == x) return e.value;
  return std::nullopt;
}

/// regress(C, a): the weakest conditions that must hold before a so that C holds after it:
/// C's conditions on variables a does not assign, together with con(a). Returns nullopt when a
/// assigns a variable a value that violates a condition of C (a can never lead to C), or when
/// the result is contradictory.
template <test_oracle Oracle>
std::optional<std::vector<Condition>> regress(const std::vector<Condition>& conds, const ActionInstance& a,
                                              Oracle& oracle) {
  std::vector<Condition> out = a.con;
  for (const auto& c : conds) {
    if (const auto v = assigned_value(a, c.var)) {
      if (!holds_for_value(c, *v, oracle)) return std::nullopt;
    } else {
      out.push_back(c);
    }
  }
  if (!normalize(out)) return std::nullopt;
  return out;
}

/// compose(a, b): the macro "a then b". con = regress(con(b), a), eff = eff(a) overridden by
/// eff(b), cost = cost(a) + cost(b). nullopt when b can never follow a.
template <test_oracle Oracle>
std::optional<ActionInstance> compose(const ActionInstance& a, const ActionInstance& b, Oracle& oracle) {
  auto con = regress(b.con, a, oracle);
  if (!con) return std::nullopt;
  ActionInstance m;
  m.template_id = macro_template;
  m.con = std::move(*con);
  m.eff = a.eff;
  m.eff.insert(m.eff.end(), b.eff.begin(), b.eff.end());
  normalize(m.eff);
  m.cost = a.cost + b.cost;
  m.bound_cost = a.bound_cost + b.bound_cost;
  for (const ActionInstance* p : a.primitives()) m.steps.push_back(*p);
  for (const ActionInstance* p : b.primitives()) m.steps.push_back(*p);
  return m;
}

}  // namespace htamp::task
