// Plan files (round trip, determinism, validation), the states along a plan, the SVG storyboard,
// and the fuzz bodies run over the corpus and over mutated inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "support/paths.hpp"
#include "htamp/core/random.hpp"
#include "htamp/io/plan_file.hpp"
#include "htamp/io/replay.hpp"
#include "htamp/io/scenario_file.hpp"
#include "htamp/io/svg.hpp"
#include "io/fuzz_scenario.hpp"

namespace fs = std::filesystem;
using namespace htamp;
using namespace htamp::io;

namespace {


std::size_t count(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (auto at = hay.find(needle); at != std::string::npos; at = hay.find(needle, at + 1)) ++n;
  return n;
}

Trajectory tiny_trajectory(double base_x, double q) {
  return {BodyConfiguration{{base_x, 0.0, 0.9, 1, 0, 0, 0}, {q, -q}},
          BodyConfiguration{{base_x, 0.0, 0.88, 1, 0, 0, 0}, {q / 2, 0.25}}};
}

/// A hand-written plan for the puzzle scenario: switch the field, fetch green_1 to the middle
/// table, switch back, walk back. Nine actions, six storyboard stages.
Plan puzzle_plan() {
  const double h = pi / 2;
  Plan p;
  p.scenario = "puzzle";
  p.solved = true;
  p.strategy = "star";
  p.seed = 7;
  p.stats = {0.81, 0.02, 9, 130, {{"move", 210}, {"pick", 40}, {"place", 35}}, std::nullopt, std::nullopt, std::nullopt};
  p.walking_geometry.box = std::array<double, 2>{0.6, 0.8};
  p.joint_names = {"LHY", "LHR"};
  const Pose2 start{0, 0, 0}, at_button{0, -0.45, -h}, at_far{2.3, 0.15, 0}, at_middle{0, 0.95, h};
  p.actions.push_back(MoveAction{start, at_button, {start, at_button}});
  p.actions.push_back(PressDownAction{"switch", at_button, tiny_trajectory(0, 0.1)});
  p.actions.push_back(MoveAction{at_button, at_far, {at_button, {0.6, -0.2, 0}, {1.2, 0, 0}, at_far}});
  p.actions.push_back(PickAction{"green_1", Side::left, at_far, {2.85, 0.15, 0.86, 1, 0, 0, 0},
                                 {0, 0, 0, 1, 0, 0, 0}, tiny_trajectory(2.3, 0.2), tiny_trajectory(2.3, 0.3)});
  p.actions.push_back(MoveHoldingAction{"green_1", at_far, at_middle, {at_far, {1.2, 0, pi}, {0.3, 0.4, h}, at_middle}});
  p.actions.push_back(PlaceAction{"green_1", "middle", at_middle, {0.0, 1.45, 0.86, 0.0},
                                  tiny_trajectory(0, 0.4), tiny_trajectory(0, 0.5)});
  p.actions.push_back(MoveAction{at_middle, at_button, {at_middle, {0.4, 0.2, 0}, at_button}});
  p.actions.push_back(PressReleaseAction{"switch", at_button, tiny_trajectory(0, 0.6)});
  p.actions.push_back(MoveAction{at_button, start, {at_button, start}});
  p.footsteps = {{0, Side::left, {0.0, 0.1, 0}}, {0, Side::right, {0.0, -0.1, -0.8}},
                 {2, Side::left, {0.6, -0.1, 0}}, {2, Side::right, {1.2, -0.1, 0}},
                 {4, Side::left, {1.2, 0.1, pi}}, {6, Side::right, {0.4, 0.1, 0}},
                 {8, Side::left, {0.1, 0.0, 0}}};
  p.final_state.robot = start;
  p.final_state.objects = {{"green_1", {"middle", {0.0, 1.45, 0.86, 0.0}}},
                           {"green_2", {"far", {2.85, -0.15, 0.86, 0.0}}}};
  p.final_state.force_fields = {{"field_far", true}, {"field_near", false}};
  p.final_state.buttons = {{"switch", ButtonState::Inactive}};
  return p;
}

double random_double(Rng& rng) {
  // Full-precision values across magnitudes, so that shortest-repr printing is really exercised.
  return uniform(rng, -1, 1) * std::pow(10.0, uniform(rng, -6, 3));
}

}  // namespace

TEST_CASE("a plan round-trips through write_plan / parse_plan, byte for byte", "[io][plan]") {
  const Plan p = puzzle_plan();
  const std::string a = write_plan(p);
  CHECK(a.rfind("{\n  \"format\": \"htamp-plan/1\",\n  \"scenario\": \"puzzle\"", 0) == 0);
  const Plan q = parse_plan(a, "a.json");
  CHECK(q.warnings.empty());
  CHECK(q == p);
  CHECK(write_plan(q) == a);
  CHECK(write_plan(p) == a);  // same Plan, same bytes

  // save_plan / load_plan through a real file.
  const fs::path f = fs::temp_directory_path() / "htamp_io_plan_test.json";
  save_plan(p, f.string());
  CHECK_FALSE(fs::exists(f.string() + ".tmp"));
  CHECK(load_plan(f.string()) == p);
  fs::remove(f);
}

TEST_CASE("doubles survive the plan file exactly", "[io][plan]") {
  Rng rng(12345);
  Plan p = puzzle_plan();
  for (Action& a : p.actions) {
    if (auto* m = std::get_if<MoveAction>(&a))
      for (Pose2& q : m->route) q = {random_double(rng), random_double(rng), random_double(rng)};
    if (auto* k = std::get_if<PickAction>(&a))
      for (BodyConfiguration& c : k->approach)
        for (double& q : c.joints) q = random_double(rng);
  }
  p.stats.planning_time_s = 0.1 + 0.2;  // 0.30000000000000004
  p.walking_geometry.box.reset();
  p.walking_geometry.radius = 0.42;
  const Plan q = parse_plan(write_plan(p), "random");
  CHECK(q == p);
  CHECK(q.stats.planning_time_s == 0.1 + 0.2);
}

TEST_CASE("an unsolved plan carries its reason and no actions", "[io][plan]") {
  Plan p;
  p.scenario = "swap";
  p.solved = false;
  p.reason = "timeout";
  p.strategy = "deferred";
  p.seed = 3;
  const std::string text = write_plan(p);
  CHECK(text.find("\"reason\": \"timeout\"") != std::string::npos);
  CHECK(text.find("final_state") == std::string::npos);
  CHECK(parse_plan(text, "u") == p);
  p.reason.clear();
  CHECK_THROWS_WITH(write_plan(p), Catch::Contains("reason"));
}

TEST_CASE("write_plan refuses what load_plan would refuse", "[io][plan]") {
  Plan p = puzzle_plan();
  std::get<PickAction>(p.actions[3]).stance.x = std::numeric_limits<double>::quiet_NaN();
  try {
    (void)write_plan(p);
    FAIL_CHECK("wrote a NaN");
  } catch (const InputError& e) {
    CHECK(e.file() == "<write_plan>");
    CHECK(e.path() == "actions[3].stance[0]");
  }
  p = puzzle_plan();
  p.strategy = "astar";
  CHECK_THROWS_AS(write_plan(p), InputError);
}

TEST_CASE("bad plan files are rejected naming the JSON path", "[io][plan][bad]") {
  const nlohmann::json good = nlohmann::json::parse(write_plan(puzzle_plan()));
  struct Case {
    const char* pointer;  // JSON pointer of the value to replace ("-" suffix: remove it)
    nlohmann::json value;
    const char* path;
  };
  const std::vector<Case> cases = {
      {"/format", "htamp-plan/0", "format"},
      {"/strategy", "astar", "strategy"},
      {"/seed", -1, "seed"},
      {"/solved", "yes", "solved"},
      {"/stats/samples/pick", 1.5, "stats.samples.pick"},
      {"/stats/planning_time_s", -2.0, "stats.planning_time_s"},
      {"/walking_geometry/radius", 0.4, "walking_geometry"},
      {"/walking_geometry/box", {0.6}, "walking_geometry.box"},
      {"/joint_names/1", "LHY", "joint_names[1]"},
      {"/actions/0/type", "teleport", "actions[0].type"},
      {"/actions/0/route", nlohmann::json::array(), "actions[0].route"},
      {"/actions/2/route/1", {0.6, -0.2}, "actions[2].route[1]"},
      {"/actions/3/hand_pose", {1, 2, 3, 1, 0, 0}, "actions[3].hand_pose"},
      {"/actions/3/grasp", {0, 0, 0, 0, 0, 0, 0}, "actions[3].grasp"},
      {"/actions/3/hand", "both", "actions[3].hand"},
      {"/actions/3/approach/1/joints", {0.1}, "actions[3].approach[1].joints"},
      {"/actions/3/depart/0/base", {0, 0, 0}, "actions[3].depart[0].base"},
      {"/actions/5/object_pose", {0, 1, 2}, "actions[5].object_pose"},
      {"/actions/7/button", 3, "actions[7].button"},
      {"/footsteps/0/action", 1, "footsteps[0].action"},
      {"/footsteps/1/action", 99, "footsteps[1].action"},
      {"/footsteps/2/foot", "middle", "footsteps[2].foot"},
      {"/final_state/buttons/switch", "on", "final_state.buttons.switch"},
      {"/final_state/objects/green_1/pose", {1, 2, 3}, "final_state.objects.green_1.pose"},
      {"/final_state/robot", {0, 0, 1e300}, "final_state.robot[2]"},
      {"/actions-", nullptr, "actions"},
      {"/final_state-", nullptr, "final_state"},
      {"/stats/expansions-", nullptr, "stats.expansions"},
  };
  for (const Case& c : cases) {
    std::string ptr = c.pointer;
    nlohmann::json j = good;
    if (ptr.back() == '-') {
      ptr.pop_back();
      const nlohmann::json::json_pointer jp(ptr);
      j[jp.parent_pointer()].erase(jp.back());
    } else {
      j[nlohmann::json::json_pointer(ptr)] = c.value;
    }
    INFO(c.pointer);
    try {
      (void)parse_plan(j.dump(), "bad_plan.json");
      FAIL_CHECK("accepted");
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(e.file() == "bad_plan.json");
      CHECK(e.path() == c.path);
    }
  }
  // Unsolved plans: a reason is required, actions are not allowed.
  nlohmann::json u = good;
  u["solved"] = false;
  CHECK_THROWS_WITH(parse_plan(u.dump(), "u.json"), Catch::StartsWith("u.json: actions"));
  u["actions"] = nlohmann::json::array();
  u["footsteps"] = nlohmann::json::array();
  CHECK_THROWS_WITH(parse_plan(u.dump(), "u.json"), Catch::StartsWith("u.json: reason"));
  CHECK_THROWS_WITH(parse_plan("{\"format\": \"htamp-plan/1\",}", "t.json"), Catch::StartsWith("t.json: line 1, column 27"));
  CHECK_THROWS_AS(load_plan("/nonexistent/plan.json"), InputError);
}

TEST_CASE("states along a plan follow picks, places and the wiring", "[io][replay]") {
  const Scenario s = load_scenario(test::examples_dir() + "/puzzle.json");
  const Plan p = puzzle_plan();
  const auto st = states_along(s, p);
  REQUIRE(st.size() == p.actions.size() + 1);
  CHECK(st[0].force_fields.at("field_far"));
  CHECK_FALSE(st[0].force_fields.at("field_near"));
  CHECK(st[2].buttons.at("switch") == ButtonState::Active);
  CHECK_FALSE(st[2].force_fields.at("field_far"));
  CHECK(st[2].force_fields.at("field_near"));
  CHECK(st[4].held == std::optional<std::string>("green_1"));
  CHECK(st[4].objects.at("green_1").on.empty());
  CHECK(st[4].objects.at("green_1").pose.x == Approx(2.85));
  CHECK(st[5].objects.at("green_1").pose.y == Approx(0.95 + 0.55).margin(1e-9));  // carried along
  CHECK(st[6].objects.at("green_1").on == "middle");
  CHECK_FALSE(st[6].held);
  CHECK(st[8].force_fields.at("field_far"));
  CHECK(st[8].buttons.at("switch") == ButtonState::Inactive);
  CHECK(st[9].robot == Pose2{0, 0, 0});
  // The final state written in the plan is the replayed one.
  for (const auto& [name, o] : p.final_state.objects) CHECK(st.back().objects.at(name).on == o.on);
  CHECK(st.back().force_fields == p.final_state.force_fields);
  // final_state_of: the plan file's final_state of the replayed end (what the planner writes).
  const FinalState f = final_state_of(st.back());
  CHECK(f.robot == Pose2{0, 0, 0});
  CHECK(f.force_fields == st.back().force_fields);
  CHECK(f.buttons.at("switch") == ButtonState::Inactive);
  const ObjectPlacement& g = st.back().objects.at("green_1");
  CHECK(f.objects.at("green_1").on == "middle");
  CHECK(f.objects.at("green_1").pose == ObjectPoseArray{g.pose.x, g.pose.y, g.z, g.pose.yaw});
  CHECK(f.objects.size() == s.objects.size());

  Plan bad = p;
  std::get<PlaceAction>(bad.actions[5]).table = "nowhere";
  CHECK_THROWS_WITH(states_along(s, bad, "bad.json"), Catch::StartsWith("bad.json: actions[5].table"));
  bad = p;
  std::get<PickAction>(bad.actions[3]).object = "green_9";
  CHECK_THROWS_WITH(states_along(s, bad), Catch::Contains("actions[3].object"));
}

TEST_CASE("the storyboard has one panel per stage and every kind of element", "[io][svg]") {
  const Scenario s = load_scenario(test::examples_dir() + "/puzzle.json");
  const Plan p = puzzle_plan();
  const auto stages = plan_stages(p);
  REQUIRE(stages.size() == 6);  // start, press_down, pick, place, press_release, walk
  CHECK(stages[0].title == "start");
  CHECK(stages[1].actions == std::vector<std::size_t>{0, 1});
  CHECK(stages[2].title == "pick green_1");
  CHECK(stages[3].title == "place green_1 on middle");
  CHECK(stages[5].actions == std::vector<std::size_t>{8});

  const std::string svg = render_svg(s, p);
  CHECK(svg == render_svg(s, p));  // deterministic
  CHECK(count(svg, "<g class=\"panel\"") == 6);
  CHECK(count(svg, "class=\"table\"") == 3 * 6);
  CHECK(count(svg, "class=\"object") == 2 * 6);
  CHECK(count(svg, "class=\"object held\"") == 1);  // the pick panel
  CHECK(count(svg, "class=\"field enabled\"") == 6);  // exactly one field on in every panel
  CHECK(count(svg, "class=\"field disabled\"") == 6);
  CHECK(count(svg, "class=\"button active\"") == 3);  // after press_down, pick, place
  CHECK(count(svg, "class=\"button inactive\"") == 3);
  CHECK(count(svg, "<polyline class=\"route\"") == 4);
  CHECK(count(svg, "<polyline class=\"route holding\"") == 1);
  CHECK(count(svg, "class=\"footstep left\"") == 4);
  CHECK(count(svg, "class=\"footstep right\"") == 3);
  CHECK(count(svg, "class=\"stance\"") == 5);
  CHECK(count(svg, "class=\"robot start\"") == 1);
  CHECK(svg.find("fill=\"green\"") != std::string::npos);
  CHECK(svg.find("url(#hatch)") != std::string::npos);
  CHECK(svg.find("stroke-dasharray") != std::string::npos);
  CHECK(svg.find("nan") == std::string::npos);

  // Left for a look (rsvg-convert them): the storyboard and the three scenario pictures.
  const fs::path dir = fs::temp_directory_path() / "htamp_io_pictures";
  fs::create_directories(dir);
  std::ofstream(dir / "storyboard_puzzle.svg") << svg;
  for (const char* name : {"blocks", "swap", "puzzle"})
    std::ofstream(dir / (std::string("scenario_") + name + ".svg"))
        << render_scenario_svg(load_scenario(test::examples_dir() + "/" + name + ".json"));
}

TEST_CASE("names in SVG text are escaped", "[io][svg]") {
  Scenario s = load_scenario(test::examples_dir() + "/blocks.json");
  s.tables[0].name = "<A&B>";
  for (ObjectSpec& o : s.objects) o.on = "<A&B>";
  const std::string svg = render_scenario_svg(s);
  CHECK(svg.find("&lt;A&amp;B&gt;") != std::string::npos);
  CHECK(svg.find("<A&B>") == std::string::npos);
  CHECK(svg.find("scenario blocks - start state") != std::string::npos);
  CHECK(count(svg, "<g class=\"panel\"") == 1);
}

TEST_CASE("the fuzz bodies survive the corpus and mutated inputs", "[io][fuzz]") {
  std::vector<std::string> seeds;
  for (const auto& dir : {std::string(HTAMP_TEST_DATA_DIR) + "/bad/scenario", test::examples_dir()})
    for (const auto& e : fs::directory_iterator(dir)) {
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream ss;
      ss << in.rdbuf();
      seeds.push_back(ss.str());
    }
  const std::string plan_text = write_plan(puzzle_plan());
  Rng rng(99);
  auto mutate = [&rng](std::string t) {
    const int edits = 1 + static_cast<int>(uniform_index(rng, 4));
    for (int k = 0; k < edits && !t.empty(); ++k) {
      const std::size_t at = uniform_index(rng, t.size());
      switch (uniform_index(rng, 4)) {
        case 0: t[at] = static_cast<char>(uniform_index(rng, 256)); break;
        case 1: t.erase(at, 1 + uniform_index(rng, 8)); break;
        case 2: t.insert(at, 1, "{}[],:\"0e-9"[uniform_index(rng, 11)]); break;
        default: t.resize(at); break;
      }
    }
    return t;
  };
  auto run = [](int (*f)(const std::uint8_t*, std::size_t), const std::string& t) {
    return f(reinterpret_cast<const std::uint8_t*>(t.data()), t.size());
  };
  for (const std::string& t : seeds) {
    CHECK(run(fuzz_scenario, t) == 0);
    for (int i = 0; i < 40; ++i) CHECK(run(fuzz_scenario, mutate(t)) == 0);
  }
  for (int i = 0; i < 400; ++i) CHECK(run(fuzz_plan, mutate(plan_text)) == 0);
}
