#pragma once
// The `domain` concept: what a planning problem hands to HBF. Toy models live in tests/task/;
// the humanoid model (samplers calling whole-body IK and motion planners) implements the same.

#include <concepts>
#include <optional>
#include <string>
#include <vector>

#include "htamp/core/random.hpp"
#include "htamp/core/stop.hpp"
#include "htamp/task/action.hpp"

namespace htamp::task {

enum class SampleStatus {
  Produced,   ///< one new action instance (it may still duplicate an earlier one)
  Failed,     ///< this attempt produced nothing (IK or motion planning failed); try again later
  Exhausted,  ///< this sampler will never produce again; the planner stops calling it
};

/// One call's outcome: a status and, when Produced, the action (template and parameter values).
template <class Value>
struct SampleResult {
  SampleStatus status = SampleStatus::Failed;
  ActionSpec<Value> action;

  static SampleResult produced(TemplateId t, std::vector<Value> args) {
    return {SampleStatus::Produced, {t, std::move(args)}};
  }
  static SampleResult failed() { return {SampleStatus::Failed, {}}; }
  static SampleResult exhausted() { return {SampleStatus::Exhausted, {}}; }
};

/// What the planner passes to every sampler call.
struct SampleContext {
  Rng& rng;             ///< the planner's generator: the only randomness a sampler may use
  StopCondition budget; ///< this call's budget (per-sample time, the planner's deadline and cancel flag)
};

/// What a refinement did (domain requirement 11).
enum class Refinement { Infeasible, Unchanged, Refined };

/// A domain for the HBF planner.
///
/// Syntactic requirements (checked by the concept): the members used below.
/// Semantic requirements (documented, not checkable):
///  1. `variables()` names the state variables; the order fixes their VarIds 0..n-1. It, `templates()`,
///     `initial_state()` and `goal()` return the same thing every call.
///  2. `templates()[t]` is template t; its `instantiate` is a pure function of the arguments and gives
///     every action a cost > 0.
///  3. `initial_state()` has one entry per variable (None allowed); `goal()` is a conjunction of
///     conditions (equalities or tests, e.g. "block j in region B").
///  4. `hash_value` is consistent with `operator==` on Value (equal values, equal hashes).
///  5. `test(kind, args, value)` is a pure function (the planner evaluates each (test, value) once and
///     caches the answer); `value` is the variable's value, None included.
///  6. `conditioned_on(c)` names the one state variable x (if any) whose value the sampler for c reads,
///     e.g. a Move to q reads r. The planner then keeps one sampler per (c, value of x): for each value
///     seen in an evaluated state, `make_sampler(c, &value)` is called once; otherwise once with nullptr.
///  7. The sampler returned by `make_sampler(c, given)` is resumable: each `next(ctx)` call makes one
///     attempt within `ctx.budget` and returns Produced (an action whose eff makes c true: an equality's
///     value assigned, or a value passing the test), Failed, or Exhausted (never called again). It uses
///     only `ctx.rng` for randomness, so the same seed gives the same samples and the same plan.
///  8. A sampler may be expensive (IK, motion planning) and may fail; the planner bounds how often it
///     calls samplers per evaluation and reuses every produced action from every later state.
///  9. Optional: a sampler with `std::string name() const` reports its statistics under that name.
/// 10. Optional: `std::vector<VarId> black_variables() const` names the variables the red-black
///     heuristic (HeuristicKind::RedBlack) keeps single-valued: those whose one-value-at-a-time
///     nature the plan must work around (a hand holds one thing; a switch is up or down). Without
///     it, RedBlack is h_FF.
/// 11. Optional (`refinable_domain`): `Refinement refine(const ActionSpec<Value>& a, SampleContext&
///     ctx) const`, HBF's deferred evaluation of a sample's expensive part. A sampler may produce an
///     action whose costly geometry is not computed yet (its tests answered from a stand-in that
///     may be optimistic). Before the search evaluates a state reached through a or takes it as the
///     goal, it calls refine(a) once: Infeasible means a is infeasible after all (the planner drops
///     it from the graph for good); Refined means a is now fully computed, and its tests may answer
///     differently (the planner forgets their cached answers and checks a again from the state it
///     was applied in); Unchanged means a had nothing deferred.
template <class D>
concept domain =
    std::equality_comparable<typename D::Value> && std::copy_constructible<typename D::Value> &&
    std::move_constructible<typename D::Sampler> &&
    requires(const D& d, typename D::Sampler& sampler, const typename D::Value& v,
             const ConditionSpec<typename D::Value>& c, const std::optional<typename D::Value>* given,
             SampleContext& ctx, TestKind kind, const std::vector<typename D::Value>& args,
             const std::optional<typename D::Value>& maybe_value) {
      { d.variables() } -> std::convertible_to<std::vector<std::string>>;
      { d.templates() } -> std::convertible_to<std::vector<ActionTemplate<typename D::Value>>>;
      { d.initial_state() } -> std::convertible_to<std::vector<std::optional<typename D::Value>>>;
      { d.goal() } -> std::convertible_to<std::vector<ConditionSpec<typename D::Value>>>;
      { d.hash_value(v) } -> std::convertible_to<std::size_t>;
      { d.test(kind, args, maybe_value) } -> std::same_as<bool>;
      { d.conditioned_on(c) } -> std::same_as<std::optional<VarId>>;
      { d.make_sampler(c, given) } -> std::same_as<typename D::Sampler>;
      { sampler.next(ctx) } -> std::same_as<SampleResult<typename D::Value>>;
    };

/// A domain with requirement 11: some sampled actions are refined when the search applies them.
template <class D>
concept refinable_domain = domain<D> && requires(const D& d, const ActionSpec<typename D::Value>& a, SampleContext& ctx) {
  { d.refine(a, ctx) } -> std::same_as<Refinement>;
};

}  // namespace htamp::task
