#pragma once
// The whole pipeline for one scenario: world and robot -> humanoid domain -> HBF search ->
// routes for a deferred strategy -> footsteps (post-processing, timed apart) -> io::Plan.

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "htamp/core/random.hpp"
#include "htamp/core/stop.hpp"
#include "htamp/humanoid/domain.hpp"
#include "htamp/humanoid/execution_time.hpp"
#include "htamp/humanoid/geometry.hpp"
#include "htamp/humanoid/options.hpp"
#include "htamp/humanoid/shorten.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/io/plan.hpp"
#include "htamp/io/replay.hpp"
#include "htamp/io/scenario.hpp"
#include "htamp/task/search.hpp"
#include "htamp/walking/footsteps.hpp"

namespace htamp::humanoid {

/// Plans `scenario` end to end for `robot` (any humanoid_robot) in collision backend `Backend`
/// (`prototype` carries the backend's parameters). Never returns a plan that breaks a constraint
/// the geometry checks; an unsolved outcome carries `plan.reason` ("timeout", "cancelled",
/// "infeasible: ...").
template <collision::collision_backend Backend, humanoid_robot R>
PlanOutcome plan_scenario(const R& robot, const io::Scenario& scenario, const PlannerOptions& options,
                          const Backend& prototype = Backend{}) {
  const Clock::time_point t0 = Clock::now();
  HTAMP_CHECK(options.threads >= 1 && options.threads <= 64,
              "PlannerOptions::threads must be in [1, 64], not " + std::to_string(options.threads));
  HTAMP_CHECK(options.geometry.approach_lift >= 0 && options.geometry.approach_lift <= 0.5,
              "GeometryParams::approach_lift must be in [0, 0.5] m, not " + std::to_string(options.geometry.approach_lift));
  HTAMP_CHECK(options.geometry.max_detour == 0 || (options.geometry.max_detour >= 1 && options.geometry.max_detour <= 10),
              "GeometryParams::max_detour must be 0 (off) or in [1, 10], not " + std::to_string(options.geometry.max_detour));
  StopCondition stop;
  stop.set_time_limit(options.time_limit);
  if (options.cancel) stop.set_cancel_flag(options.cancel);

  PlanOutcome out;
  io::Plan& plan = out.plan;
  plan.scenario = scenario.name;
  plan.strategy = detail_planner::strategy_name(options.strategy);
  plan.seed = options.seed;
  plan.robot = std::string(robot.name());

  GeometryParams gp = options.geometry;
  gp.strategy = options.strategy;
  using Geometry = HumanoidGeometry<R, Backend>;
  Geometry geo(robot, scenario, gp, prototype);
  geo.set_threads(options.threads);
  plan.joint_names = plan_joint_names(robot.model);
  plan.walking_geometry = plan_walking_geometry(geo.walking_volume());

  HumanoidDomain<Geometry> domain(geo);
  static_assert(task::refinable_domain<HumanoidDomain<Geometry>>);
  task::HbfParams hp = options.hbf;
  hp.samples_per_evaluation = gp.samples_per_evaluation;
  hp.refine_relaxed_plan = hp.refine_relaxed_plan && gp.lazy_standing;  // else nothing is pending
  hp.progress_every = options.progress ? options.progress_every : 0;
  Rng rng(options.seed);
  const auto result = task::plan_hbf(domain, hp, rng, stop, options.progress);
  out.search = result.stats;
  out.counters = geo.counters();

  const auto fail = [&](std::string reason) {
    plan.solved = false;
    plan.actions.clear();
    plan.footsteps.clear();
    plan.reason = std::move(reason);
    plan.stats.planning_time_s = seconds_since(t0);
    plan.stats.expansions = result.stats.expansions;
    plan.stats.samples = geo.counters().by_kind();
    return out;
  };
  if (!result.solved()) {
    switch (result.status) {
      case Status::Stopped: {
        const std::string why = geo.diagnose();
        return fail(why.empty() ? "timeout" : "timeout: " + why);
      }
      case Status::Cancelled: return fail("cancelled");
      default: return fail("infeasible: the search space was exhausted");
    }
  }

  // Walk a task plan: the state before each step tells which fields are on (for deferred routes
  // and footsteps); every step becomes its io::Plan entry. Empty on success, else the failure.
  // How hard build() plans each walk again (HumanoidGeometry::reroute): two fresh RRT-connect
  // routes unless within a fifth of turning, walking straight and turning; the anytime phase
  // that improves the walks (below) asks for more.
  int reroute_tries = 2;
  bool reroute_until_near_straight = true;
  const auto build = [&](const TaskPlan& tp, io::Plan& into) -> std::string {
    into.actions.clear();
    into.footsteps.clear();
    const Records& rec = geo.records();
    // Which force fields are on in the state before step i.
    const auto fields_on_before = [&](std::size_t i) { return domain.fields_on(tp.states[i]); };
    std::vector<std::size_t> first_step;     // per plan action: its first step of the task plan
    for (std::size_t i = 0; i < tp.steps.size(); ++i) {
      const auto& spec = tp.steps[i];
      const std::vector<bool> fields_on = fields_on_before(i);
      const auto& a = spec.args;
      // A walk that follows a walk continues it: the robot does not stop between two routes, and
      // the plan has one walking action where the search took two (the same held object; no press
      // between them, so the same fields are on).
      const bool continues = i > 0 && is_walk(spec.template_id) && spec.template_id == tp.steps[i - 1].template_id &&
                             (spec.template_id == move_template || a[3] == tp.steps[i - 1].args[3]);
      if (!continues) first_step.push_back(i);
      switch (spec.template_id) {
        case move_template:
        case move_holding_template: {
          const bool holding = spec.template_id == move_holding_template;
          const Route& route = rec.routes[a[holding ? 4 : 2].id];
          std::vector<Pose2> waypoints = route.waypoints;
          if (route.deferred) {
            auto planned = geo.plan_route_now(route.from, route.to, route.holding, route.grasp, fields_on, rng, stop);
            if (!planned) return "infeasible: deferred route of action " + std::to_string(i) + " has no path";
            waypoints = std::move(*planned);
          }
          const Pose2 to = rec.stances[route.to].base;
          if (continues) {
            std::visit(
                [&](auto& w) {
                  if constexpr (requires { w.route; }) {
                    w.to = to;
                    w.route = geo.join_routes(w.route, waypoints, holding, route.grasp, fields_on, rng);
                  }
                },
                into.actions.back());
            break;
          }
          const Pose2 from = rec.stances[route.from].base;
          if (holding)
            into.actions.push_back(io::MoveHoldingAction{geo.object_name(rec.grasps[route.grasp].object), from, to, std::move(waypoints)});
          else
            into.actions.push_back(io::MoveAction{from, to, std::move(waypoints)});
          break;
        }
        case pick_template:
        case place_template: {
          const Manipulation& m = rec.manipulations[a[4].id];
          HTAMP_CHECK(!m.pending && !m.infeasible, "internal: a plan step's standing trajectory was not refined");
          const ObjectPose& pose = rec.poses[m.pose];
          std::vector<io::BodyConfiguration> in = body_configurations(robot.model, m.trajectory, false);
          std::vector<io::BodyConfiguration> back = body_configurations(robot.model, m.trajectory, true);
          if (spec.template_id == pick_template) {
            io::PickAction p;
            p.object = geo.object_name(m.subject);
            p.hand = geo.hand();
            p.stance = rec.stances[m.stance].base;
            p.hand_pose = pose_array(m.world_T_palm);
            p.grasp = pose_array(rec.grasps[m.grasp].palm_T_object);
            p.approach = std::move(in);
            p.depart = std::move(back);
            into.actions.push_back(std::move(p));
          } else {
            io::PlaceAction p;
            p.object = geo.object_name(m.subject);
            p.table = geo.table_name(pose.table);
            p.stance = rec.stances[m.stance].base;
            const Vector3 c = pose.world_T_object.translation();
            p.object_pose = {c.x(), c.y(), c.z(), pose.yaw};
            p.approach = std::move(in);
            p.depart = std::move(back);
            into.actions.push_back(std::move(p));
          }
          break;
        }
        case press_down_template:
        case press_release_template: {
          const Manipulation& m = rec.manipulations[a[2].id];
          HTAMP_CHECK(!m.pending && !m.infeasible, "internal: a plan step's standing trajectory was not refined");
          std::vector<io::BodyConfiguration> there_and_back = body_configurations(robot.model, m.trajectory, false);
          std::vector<io::BodyConfiguration> back = body_configurations(robot.model, m.trajectory, true);
          there_and_back.insert(there_and_back.end(), back.begin() + 1, back.end());
          if (spec.template_id == press_down_template)
            into.actions.push_back(io::PressDownAction{geo.button_name(m.subject), rec.stances[m.stance].base, there_and_back});
          else
            into.actions.push_back(io::PressReleaseAction{geo.button_name(m.subject), rec.stances[m.stance].base, there_and_back});
          break;
        }
        default:
          return "internal: unknown action template";
      }
    }
    // Each walk of the final plan walked facing where it goes, where that takes fewer steps, and
    // planned again from end to end in the world as it is then, kept where that takes fewer.
    for (std::size_t k = 0; k < into.actions.size(); ++k) {
      const auto& spec = tp.steps[first_step[k]];
      if (!is_walk(spec.template_id)) continue;
      const bool holding = spec.template_id == move_holding_template;
      const Route& route = rec.routes[spec.args[holding ? 4 : 2].id];
      std::vector<Pose2>& walked = *io::route_of(into.actions[k]);
      walked = geo.reroute(std::move(walked), holding, route.grasp, fields_on_before(first_step[k]), rng, reroute_tries,
                           reroute_until_near_straight);
    }
    // Footsteps: the paper's post-processing, for the final plan's routes only.
    const Clock::time_point tf = Clock::now();
    for (std::size_t i = 0; i < into.actions.size(); ++i) {
      const std::vector<Pose2>* route = io::route_of(into.actions[i]);
      if (!route || route->size() < 2) continue;
      const std::vector<bool> fields_on = fields_on_before(first_step[i]);
      const auto steps = walking::plan_footsteps(*route, geo.footstep_params(),
                                                 [&](walking::Foot foot, const Pose2& sole) {
                                                   return geo.footprint_clear(foot, sole, fields_on);
                                                 });
      if (!steps.ok()) return "infeasible: footsteps of action " + std::to_string(i) + ": " + steps.failure;
      for (const auto& s : steps.steps)
        into.footsteps.push_back({i, s.foot, s.pose});
    }
    into.stats.footstep_time_s = seconds_since(tf);

    // The final state, replayed from the actions (io/replay.hpp, as the pictures and the validator
    // see the plan). A plan of ours that does not replay is an internal error, not bad input.
    try {
      io::WorldState end = io::initial_state(scenario);
      for (std::size_t i = 0; i < into.actions.size(); ++i) io::apply_action(scenario, end, into.actions[i], i);
      if (end.held) return "internal: \"" + *end.held + "\" is still held at the end";
      into.final_state = io::final_state_of(end);
    } catch (const io::InputError& e) {
      return std::string("internal: the plan does not replay: ") + e.what();
    }
    return {};
  };

  // What making the samples of a task plan took (PlanOutcome::sample_seconds).
  const auto sample_seconds = [&](const TaskPlan& tp) {
    const Records& rec = geo.records();
    double t = 0;
    for (const auto& step : tp.steps) {
      switch (step.template_id) {
        case move_template: t += rec.routes[step.args[2].id].seconds; break;
        case move_holding_template: t += rec.routes[step.args[4].id].seconds; break;
        case pick_template:
        case place_template: t += rec.manipulations[step.args[4].id].seconds; break;
        default: t += rec.manipulations[step.args[2].id].seconds; break;
      }
    }
    return t;
  };
  // A solved search's plan as an io::Plan: without its stance loops and needless actions
  // (humanoid/shorten.hpp) when that plan passes the validator, else without its stance loops
  // when that one does, otherwise as the search found it.
  struct Realized {
    std::string failure;             // empty on success
    std::size_t loop_steps_dropped = 0;
    std::size_t needless_steps_dropped = 0;
    std::string shortening_failure;  // why a shortened plan was not used, if one was tried
    double sample_seconds = 0;
  };
  const auto realize = [&](const task::HbfResult<Value>& found, io::Plan& into) {
    Realized r;
    TaskPlan searched{found.plan, found.states};
    TaskPlan looped = searched;
    const std::size_t loops = drop_stance_loops(geo, domain, looped, rng, stop);
    TaskPlan lean = looped;
    const std::size_t needless = options.elimination_draws < 0 ? 0
                                 : drop_needless_actions(geo, domain, lean, options.elimination_draws, rng, stop);
    struct Candidate {
      const TaskPlan* plan;
      std::size_t loops, needless;
    };
    std::vector<Candidate> candidates;
    if (needless > 0) candidates.push_back({&lean, loops, needless});
    if (loops > 0) candidates.push_back({&looped, loops, 0});
    candidates.push_back({&searched, 0, 0});
    std::string& failure = r.failure;
    for (const Candidate& c : candidates) {
      failure = build(*c.plan, into);
      if (c.plan != &searched) {
        if constexpr (detail_validate::naming_backend<Backend>) {
          if (failure.empty()) {
            into.solved = true;
            if (!validate_plan<Backend>(robot, scenario, into, ValidateOptions{}, prototype).valid())
              failure = "the shortened plan fails the validator";
            into.solved = false;
          }
        }
        if (!failure.empty()) {
          if (r.shortening_failure.empty()) r.shortening_failure = failure;
          continue;
        }
      }
      r.loop_steps_dropped = c.loops;
      r.needless_steps_dropped = c.needless;
      r.sample_seconds = sample_seconds(*c.plan);
      break;
    }
    if (!failure.empty()) return r;
    into.solved = true;
    into.stats.plan_length = into.actions.size();
    const ExecutionTime et = execution_time(into, robot.model, geo.footstep_params().step_duration);
    into.stats.execution_time_s = et.total();
    into.stats.walking_time_s = et.walking_s;
    into.stats.standing_time_s = et.standing_s;
    return r;
  };
  const auto keep = [&](const Realized& r) {
    out.loop_steps_dropped = r.loop_steps_dropped;
    out.needless_steps_dropped = r.needless_steps_dropped;
    out.shortening_failure = r.shortening_failure;
    out.sample_seconds = r.sample_seconds;
  };
  {
    const Realized r = realize(result, plan);
    if (!r.failure.empty()) return fail(r.failure);
    keep(r);
  }
  out.improvements.push_back({seconds_since(t0), *plan.stats.execution_time_s, plan.actions.size()});

  // Anytime improvement: search again (the samples of the earlier searches kept in the records,
  // new ones drawn) under a cost bound, the last plan's seconds to carry out, so that only
  // cheaper plans are found; a plan of lower execution time replaces the incumbent.
  if (options.optimize > 0) {
    const StopCondition anytime = stop.with_budget(options.optimize);
    task::HbfParams ap = hp;
    ap.progress_every = 0;
    double bound = result.bound_cost;
    std::size_t expansions = result.stats.expansions;
    std::optional<task::HbfResult<Value>> improved;  // the search result behind `plan`, once replaced
    // A quarter of the budget to searching (a search under the bound that finds nothing cheaper runs to
    // its end), the rest to the walks (below).
    const StopCondition searching = anytime.with_budget(0.25 * options.optimize);
    while (!searching.should_stop()) {
      ap.cost_bound = bound;
      auto again = task::plan_hbf(domain, ap, rng, searching, {});
      expansions += again.stats.expansions;
      if (!again.solved()) break;  // out of time, or nothing cheaper under the bound
      bound = std::min(bound, again.bound_cost);
      io::Plan candidate = plan;
      const Realized r = realize(again, candidate);
      if (!r.failure.empty()) continue;
      if (*candidate.stats.execution_time_s < *plan.stats.execution_time_s) {
        plan = std::move(candidate);
        keep(r);
        out.search = again.stats;
        out.improvements.push_back({seconds_since(t0), *plan.stats.execution_time_s, plan.actions.size()});
        improved = std::move(again);
      }
    }
    // What is left of the budget goes to the walks of the best plan's task plan: it is made again
    // with every walk planned afresh eight times (each kept at its fewest footsteps) and action
    // elimination drawn again (each walk the fewest-step one found between its ends so far), and
    // kept when it takes less time to carry out. Walking is most of
    // the execution time, and a search under the cost bound ends once no cheaper task plan is
    // found, often within the first second.
    reroute_tries = 8;
    reroute_until_near_straight = false;
    geo.remember_walks(true);
    const task::HbfResult<Value>& best = improved ? *improved : result;
    for (int failures = 0; !anytime.should_stop() && failures < 8;) {
      io::Plan candidate = plan;
      const Realized r = realize(best, candidate);
      if (!r.failure.empty()) {
        ++failures;
        continue;
      }
      if (*candidate.stats.execution_time_s < *plan.stats.execution_time_s) {
        plan = std::move(candidate);
        keep(r);
        out.improvements.push_back({seconds_since(t0), *plan.stats.execution_time_s, plan.actions.size()});
      }
    }
    out.search.expansions = expansions;
  }
  // The paper's planning time: everything but the footsteps (timed apart, in build).
  plan.stats.planning_time_s = seconds_since(t0) - plan.stats.footstep_time_s;
  plan.stats.expansions = out.search.expansions;
  plan.stats.samples = geo.counters().by_kind();
  out.counters = geo.counters();
  return out;
}

}  // namespace htamp::humanoid
