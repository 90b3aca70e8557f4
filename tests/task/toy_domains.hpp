#pragma once
// Toy models of htamp::task::domain, used by the tests and by benchmarks/hbf.cpp:
//  - BlocksWorld: discrete, finite samplers (each enumerates its achievers, then is exhausted);
//  - LineWorld: 1-D continuous pick-and-place with points and regions; samplers draw poses;
//  - GateWorld: LineWorld plus a force-field gate and a button: non-monotonic, the button must be
//    pressed (disabling the field) and released again, since the goal restores the start state.

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "htamp/core/random.hpp"
#include "htamp/task/task.hpp"

namespace toy {

using htamp::task::ActionBody;
using htamp::task::ActionSpec;
using htamp::task::ActionTemplate;
using htamp::task::ConditionSpec;
using htamp::task::SampleContext;
using htamp::task::SampleResult;
using htamp::task::TemplateId;
using htamp::task::TestKind;
using htamp::task::VarId;

/// A sampler over a fixed list of achievers: one per call, then Exhausted.
template <class Value>
struct ListSampler {
  std::vector<ActionSpec<Value>> achievers;
  std::size_t next_index = 0;
  std::string label = "list";

  SampleResult<Value> next(SampleContext&) {
    if (next_index >= achievers.size()) return SampleResult<Value>::exhausted();
    const auto& a = achievers[next_index++];
    return SampleResult<Value>::produced(a.template_id, a.args);
  }
  std::string name() const { return label; }
};

/// What the discrete toys (integer values, no lazy tests, no state-conditioned samplers) share.
struct DiscreteToy {
  std::size_t hash_value(int v) const { return std::hash<int>{}(v); }
  bool test(TestKind, const std::vector<int>&, const std::optional<int>&) const { return false; }
  std::optional<VarId> conditioned_on(const ConditionSpec<int>&) const { return std::nullopt; }
};

// ---------------------------------------------------------------------------------------------
/// Blocks world with one hand. Variables: pos[b] (the block under b, or table; None while held),
/// top[b] (the block on b; None when clear), hand (the held block; None when empty).
struct BlocksWorld : DiscreteToy {
  using Value = int;
  using Sampler = ListSampler<int>;
  static constexpr int table = -1;
  static constexpr int any = -2;  // goal entry: no requirement
  enum : TemplateId { pickup, putdown, unstack, stack };

  std::vector<int> init_below;  // per block: table or the block it stands on
  std::vector<int> goal_below;  // per block: table, a block, or any

  /// A tower 0 on 1 on ... on n-1 on the table, to be rebuilt upside down.
  static BlocksWorld reverse_tower(int n) {
    BlocksWorld w;
    for (int b = 0; b < n; ++b) {
      w.init_below.push_back(b + 1 < n ? b + 1 : table);
      w.goal_below.push_back(b == 0 ? table : b - 1);
    }
    return w;
  }

  int n() const { return static_cast<int>(init_below.size()); }
  VarId pos(int b) const { return static_cast<VarId>(b); }
  VarId top(int b) const { return static_cast<VarId>(n() + b); }
  VarId hand() const { return static_cast<VarId>(2 * n()); }

  std::vector<std::string> variables() const {
    std::vector<std::string> v;
    for (int b = 0; b < n(); ++b) v.push_back("pos" + std::to_string(b));
    for (int b = 0; b < n(); ++b) v.push_back("top" + std::to_string(b));
    v.push_back("hand");
    return v;
  }

  std::vector<ActionTemplate<int>> templates() const {
    const BlocksWorld w = *this;  // by value: the templates stay valid whatever happens to *this
    return {
        {"pickup", {{"b", "block"}},
         [w](const std::vector<int>& a, ActionBody<int>& x) {
           x.require_none(w.hand()).require(w.pos(a[0]), table).require_none(w.top(a[0]));
           x.assign(w.hand(), a[0]).assign_none(w.pos(a[0]));
         }},
        {"putdown", {{"b", "block"}},
         [w](const std::vector<int>& a, ActionBody<int>& x) {
           x.require(w.hand(), a[0]);
           x.assign_none(w.hand()).assign(w.pos(a[0]), table);
         }},
        {"unstack", {{"b", "block"}, {"c", "block"}},
         [w](const std::vector<int>& a, ActionBody<int>& x) {
           x.require_none(w.hand()).require(w.pos(a[0]), a[1]).require_none(w.top(a[0])).require(w.top(a[1]), a[0]);
           x.assign(w.hand(), a[0]).assign_none(w.pos(a[0])).assign_none(w.top(a[1]));
         }},
        {"stack", {{"b", "block"}, {"c", "block"}},
         [w](const std::vector<int>& a, ActionBody<int>& x) {
           x.require(w.hand(), a[0]).require_none(w.top(a[1]));
           x.assign_none(w.hand()).assign(w.pos(a[0]), a[1]).assign(w.top(a[1]), a[0]);
         }},
    };
  }

  std::vector<std::optional<int>> initial_state() const {
    std::vector<std::optional<int>> s(2 * n() + 1);
    for (int b = 0; b < n(); ++b) {
      s[pos(b)] = init_below[b];
      if (init_below[b] != table) s[top(init_below[b])] = b;
    }
    return s;
  }
  std::vector<ConditionSpec<int>> goal() const {
    std::vector<ConditionSpec<int>> g;
    for (int b = 0; b < n(); ++b)
      if (goal_below[b] != any) g.push_back(ConditionSpec<int>::equals(pos(b), goal_below[b]));
    return g;
  }

  /// Every action whose effect makes c true.
  Sampler make_sampler(const ConditionSpec<int>& c, const std::optional<int>*) const {
    Sampler s;
    auto add = [&](TemplateId t, std::vector<int> args) { s.achievers.push_back({t, std::move(args)}); };
    const int x = static_cast<int>(c.var);
    if (x < n()) {  // pos[b]
      const int b = x;
      s.label = "place block";
      if (!c.value) {
        add(pickup, {b});
        for (int d = 0; d < n(); ++d)
          if (d != b) add(unstack, {b, d});
      } else if (*c.value == table) {
        add(putdown, {b});
      } else if (*c.value != b) {
        add(stack, {b, *c.value});
      }
    } else if (x < 2 * n()) {  // top[c]
      const int d = x - n();
      s.label = "clear block";
      if (!c.value) {
        for (int b = 0; b < n(); ++b)
          if (b != d) add(unstack, {b, d});
      } else if (*c.value != d) {
        add(stack, {*c.value, d});
      }
    } else {  // hand
      s.label = "hand";
      if (c.value) {
        add(pickup, {*c.value});
        for (int d = 0; d < n(); ++d)
          if (d != *c.value) add(unstack, {*c.value, d});
      } else {
        for (int b = 0; b < n(); ++b) add(putdown, {b});
        for (int b = 0; b < n(); ++b)
          for (int d = 0; d < n(); ++d)
            if (b != d) add(stack, {b, d});
      }
    }
    return s;
  }
};
static_assert(htamp::task::domain<BlocksWorld>);

// ---------------------------------------------------------------------------------------------
/// 1-D pick-and-place: a robot at r on a line, objects o_i (points of radius `radius`), a goal region.
/// Picking and placing happen with the robot at the object's position. With `gate`, a force field at
/// `gate_x` (f = 1 on, None off) blocks every move across it; PressDown at `button_x` turns it off
/// (b = 1), PressRelease turns it on again (b = 0). Values: int (labels, b, f) or double (positions).
struct LineWorld {
  using Value = std::variant<int, double>;
  enum : TemplateId { move, pick, place, press_down, press_release };
  enum : TestKind { cfree = 1, in_region = 2 };

  double radius = 0.5;
  double lo = 0, hi = 10;
  double robot0 = 0;
  std::vector<double> init;  // object positions
  double region_lo = 5, region_hi = 10;
  bool gate = false;
  double gate_x = 0, button_x = 0;

  /// n objects spaced 2 apart from x = 1, all to bring into a region of width 3n further right.
  static LineWorld pick_place(int n, bool with_gate = false) {
    LineWorld w;
    for (int i = 0; i < n; ++i) w.init.push_back(1.0 + 2.0 * i);
    w.region_lo = 2.0 * n + 2.0;
    w.region_hi = w.region_lo + 3.0 * n;
    w.lo = -2.0;
    w.hi = w.region_hi + 1.0;
    w.gate = with_gate;
    w.gate_x = 2.0 * n + 1.0;
    w.button_x = -1.0;
    return w;
  }

  int n() const { return static_cast<int>(init.size()); }
  VarId r() const { return 0; }
  VarId h() const { return 1; }
  VarId b() const { return 2; }  // gate only
  VarId f() const { return 3; }  // gate only
  VarId obj(int i) const { return static_cast<VarId>((gate ? 4 : 2) + i); }

  static double num(const Value& v) { return std::get<double>(v); }
  bool crosses(double q1, double q2) const { return gate && ((q1 < gate_x) != (q2 < gate_x)); }

  std::vector<std::string> variables() const {
    std::vector<std::string> v{"r", "h"};
    if (gate) v.insert(v.end(), {"b", "f"});
    // Appended rather than "o" + to_string(i): g++ 12 warns (-Warray-bounds, a known false
    // positive) on operator+(const char*, string&&) once inlined at -O3.
    for (int i = 0; i < n(); ++i) v.push_back(std::string("o").append(std::to_string(i)));
    return v;
  }

  std::vector<ActionTemplate<Value>> templates() const {
    const LineWorld w = *this;
    using Args = std::vector<Value>;
    return {
        {"move", {{"q1", "conf"}, {"q2", "conf"}},
         [w](const Args& a, ActionBody<Value>& x) {
           x.require(w.r(), a[0]);
           if (w.crosses(num(a[0]), num(a[1]))) x.require_none(w.f());
           x.assign(w.r(), a[1]);
         }},
        {"pick", {{"j", "object"}, {"p", "pose"}},
         [w](const Args& a, ActionBody<Value>& x) {
           const int j = std::get<int>(a[0]);
           x.require(w.r(), a[1]).require_none(w.h()).require(w.obj(j), a[1]);
           x.assign(w.h(), j).assign_none(w.obj(j));
         }},
        {"place", {{"j", "object"}, {"p", "pose"}},
         [w](const Args& a, ActionBody<Value>& x) {
           const int j = std::get<int>(a[0]);
           x.require(w.r(), a[1]).require(w.h(), j);
           for (int i = 0; i < w.n(); ++i)
             if (i != j) x.require_test(w.obj(i), cfree, {a[1]});
           x.assign_none(w.h()).assign(w.obj(j), a[1]);
         }},
        {"press_down", {},
         [w](const Args&, ActionBody<Value>& x) {
           x.require(w.r(), w.button_x).require_none(w.h()).require(w.b(), 0);
           x.assign(w.b(), 1).assign_none(w.f());
         }},
        {"press_release", {},
         [w](const Args&, ActionBody<Value>& x) {
           x.require(w.r(), w.button_x).require_none(w.h()).require(w.b(), 1);
           x.assign(w.b(), 0).assign(w.f(), 1);
         }},
    };
  }

  std::vector<std::optional<Value>> initial_state() const {
    std::vector<std::optional<Value>> s{Value(robot0), std::nullopt};
    if (gate) s.insert(s.end(), {Value(0), Value(1)});
    for (double p : init) s.emplace_back(Value(p));
    return s;
  }
  std::vector<ConditionSpec<Value>> goal() const {
    std::vector<ConditionSpec<Value>> g;
    for (int i = 0; i < n(); ++i)
      g.push_back(ConditionSpec<Value>::satisfies(obj(i), in_region, {Value(region_lo), Value(region_hi)}));
    if (gate) {
      g.push_back(ConditionSpec<Value>::equals(b(), 0));
      g.push_back(ConditionSpec<Value>::equals(f(), 1));
    }
    return g;
  }
  std::size_t hash_value(const Value& v) const { return std::hash<Value>{}(v); }

  bool test(TestKind kind, const std::vector<Value>& args, const std::optional<Value>& v) const {
    if (kind == cfree) return !v || std::abs(num(*v) - num(args[0])) >= 2 * radius;
    if (kind == in_region) return v && num(*v) >= num(args[0]) && num(*v) <= num(args[1]);
    return false;
  }

  /// Moves start from the state's configuration; picks take the object from its pose in the state;
  /// "hand empty" places the object the state holds.
  std::optional<VarId> conditioned_on(const ConditionSpec<Value>& c) const {
    if (c.is_test()) return std::nullopt;
    if (c.var == r()) return r();
    if (c.var == h()) return c.value ? obj(std::get<int>(*c.value)) : h();
    return std::nullopt;
  }

  struct Sampler {
    enum Kind { none, once, place_in, place_away, place_anywhere } kind = none;
    std::string label = "none";
    ActionSpec<Value> action;  // once
    int object = 0;
    double a = 0, b = 0;  // the interval (place_in, place_anywhere) or the pose to avoid (place_away: a)
    const LineWorld* world = nullptr;

    SampleResult<Value> next(SampleContext& ctx) {
      switch (kind) {
        case none: return SampleResult<Value>::exhausted();
        case once: kind = none; return SampleResult<Value>::produced(action.template_id, action.args);
        case place_in:
        case place_anywhere: {
          const double x = htamp::uniform(ctx.rng, a, b);
          return SampleResult<Value>::produced(place, {Value(object), Value(x)});
        }
        case place_away: {
          const double x = htamp::uniform(ctx.rng, world->lo, world->hi);
          if (std::abs(x - a) < 2 * world->radius) return SampleResult<Value>::failed();
          return SampleResult<Value>::produced(place, {Value(object), Value(x)});
        }
      }
      return SampleResult<Value>::exhausted();
    }
    std::string name() const { return label; }
  };

  Sampler make_sampler(const ConditionSpec<Value>& c, const std::optional<Value>* given) const {
    Sampler s;
    s.world = this;
    auto once = [&](std::string label, TemplateId t, std::vector<Value> args) {
      s.kind = Sampler::once;
      s.label = std::move(label);
      s.action = {t, std::move(args)};
    };
    if (c.var == r()) {
      if (c.value && given && *given && !(**given == *c.value)) once("move", move, {**given, *c.value});
    } else if (c.var == h()) {
      if (c.value && given && *given) once("pick", pick, {*c.value, **given});
      else if (!c.value && given && *given) {
        s.kind = Sampler::place_anywhere;
        s.label = "place anywhere";
        s.object = std::get<int>(**given);
        s.a = lo;
        s.b = hi;
      }
    } else if (gate && c.var == b() && c.value) {
      once("press", std::get<int>(*c.value) == 1 ? press_down : press_release, {});
    } else if (gate && c.var == f()) {
      once("press", c.value ? press_release : press_down, {});
    } else if (c.var >= obj(0)) {
      const int j = static_cast<int>(c.var - obj(0));
      s.object = j;
      if (c.test == in_region) {
        s.kind = Sampler::place_in;
        s.label = "place in region";
        s.a = num(c.args[0]);
        s.b = num(c.args[1]);
      } else if (c.test == cfree) {
        s.kind = Sampler::place_away;
        s.label = "place away";
        s.a = num(c.args[0]);
      } else if (c.value) {
        once("place back", place, {Value(j), *c.value});
      }
    }
    return s;
  }
};
static_assert(htamp::task::domain<LineWorld>);

/// The non-monotonic toy: LineWorld with the gate; its own type so that it is a model in its own right.
struct GateWorld : LineWorld {
  static GateWorld make(int n) {
    GateWorld g;
    static_cast<LineWorld&>(g) = LineWorld::pick_place(n, true);
    return g;
  }
};
static_assert(htamp::task::domain<GateWorld>);

// ---------------------------------------------------------------------------------------------
/// The puzzle in miniature, discrete: three rooms in a row (far 0, middle 1, near 2), a field in
/// each doorway (far one on, near one off), a switch in the middle room that swaps them (the hand
/// must be empty to press it), and one block to carry from far to near. The only plan sets the
/// block down in the middle room while the switch is thrown back: 9 actions. Under the delete
/// relaxation the hand is empty while it holds the block and both fields are off at once, so h_FF
/// sees neither the set-down nor the second press; the red-black heuristic keeps the hand, the
/// switch and the fields single-valued (`black`; false: no black variables, RedBlack = FF).
struct DetourWorld : DiscreteToy {
  using Value = int;
  using Sampler = ListSampler<int>;
  enum : TemplateId { move, carry, pick, place, press };
  static constexpr VarId r = 0, h = 1, o = 2, sw = 3, f_far = 4, f_near = 5;
  bool black = true;

  std::vector<std::string> variables() const { return {"r", "h", "o", "sw", "f_far", "f_near"}; }
  std::vector<VarId> black_variables() const {
    if (!black) return {};
    return {h, sw, f_far, f_near};
  }
  static VarId gate(int a, int b) { return std::min(a, b) == 0 ? f_far : f_near; }

  std::vector<ActionTemplate<int>> templates() const {
    return {
        {"move", {{"a", "room"}, {"b", "room"}},
         [](const std::vector<int>& a, ActionBody<int>& x) {
           x.require(r, a[0]).require_none(h).require(gate(a[0], a[1]), 0).assign(r, a[1]);
         }},
        {"carry", {{"a", "room"}, {"b", "room"}},
         [](const std::vector<int>& a, ActionBody<int>& x) {
           x.require(r, a[0]).require(h, 0).require(gate(a[0], a[1]), 0).assign(r, a[1]);
         }},
        {"pick", {{"l", "room"}},
         [](const std::vector<int>& a, ActionBody<int>& x) {
           x.require(r, a[0]).require_none(h).require(o, a[0]).assign(h, 0).assign_none(o);
         }},
        {"place", {{"l", "room"}},
         [](const std::vector<int>& a, ActionBody<int>& x) {
           x.require(r, a[0]).require(h, 0).assign_none(h).assign(o, a[0]);
         }},
        {"press", {{"v", "switch"}},
         [](const std::vector<int>& a, ActionBody<int>& x) {
           x.require(r, 1).require_none(h).require(sw, 1 - a[0]);
           x.assign(sw, a[0]).assign(f_far, 1 - a[0]).assign(f_near, a[0]);
         }},
    };
  }
  std::vector<std::optional<int>> initial_state() const { return {1, std::nullopt, 0, 0, 1, 0}; }
  std::vector<ConditionSpec<int>> goal() const { return {ConditionSpec<int>::equals(o, 2)}; }

  /// Every action whose effect makes c true.
  Sampler make_sampler(const ConditionSpec<int>& c, const std::optional<int>*) const {
    Sampler s;
    auto add = [&](TemplateId t, std::vector<int> args) { s.achievers.push_back({t, std::move(args)}); };
    const std::vector<std::pair<int, int>> doors{{0, 1}, {1, 0}, {1, 2}, {2, 1}};
    switch (c.var) {
      case r:
        for (const auto& [a, b] : doors)
          if (b == *c.value) add(move, {a, b}), add(carry, {a, b});
        break;
      case h:
        for (int l = 0; l < 3; ++l) add(c.value ? pick : place, {l});
        break;
      case o:
        if (c.value) add(place, {*c.value});
        else for (int l = 0; l < 3; ++l) add(pick, {l});
        break;
      default:  // sw, f_far, f_near: the press that sets it
        add(press, {c.var == sw ? *c.value : c.var == f_near ? *c.value : 1 - *c.value});
    }
    return s;
  }
};
static_assert(htamp::task::domain<DetourWorld>);

}  // namespace toy
