// Scenario files: the three examples, the derived geometry, warnings, and the bad-input corpus.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "support/paths.hpp"
#include "htamp/io/scenario_file.hpp"

namespace fs = std::filesystem;
using namespace htamp;
using namespace htamp::io;

namespace {

const std::string bad_dir = std::string(HTAMP_TEST_DATA_DIR) + "/bad/scenario";
const std::string mini_path = std::string(HTAMP_TEST_DATA_DIR) + "/../io/mini_valid.json";

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Is every horizontal approach to `target` (a hand of width `palm` coming in from any direction)
/// blocked by one of `others` within `reach` of it?
bool enclosed(const Rect2& target, const std::vector<Rect2>& others, double palm, double reach) {
  for (int k = 0; k < 72; ++k) {
    const double th = k * 2 * pi / 72;
    const double start = std::max(target.half.x(), target.half.y());
    const double len = reach - start;
    const Vector2 c = target.center() + Vector2(std::cos(th), std::sin(th)) * (start + len / 2);
    const Rect2 corridor{{c.x(), c.y(), th}, Vector2(len / 2, palm / 2), 0};
    bool hit = false;
    for (const Rect2& o : others) hit = hit || overlaps(corridor, o, 0.0);
    if (!hit) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("the three example scenarios load and validate", "[io][scenario]") {
  for (const char* name : {"blocks", "swap", "puzzle"}) {
    INFO(name);
    const Scenario s = load_scenario(test::examples_dir() + "/" + name + ".json");
    CHECK(s.name == name);
    CHECK(s.warnings.empty());
    CHECK(s.robot.model == "drchubo");
    CHECK(s.robot.model_path.empty());
    for (const TableSpec& t : s.tables) {
      CHECK(t.size.z() >= 0.7);
      CHECK(t.size.z() <= 1.0);
    }
    for (const ObjectSpec& o : s.objects) {
      CHECK(o.size.x() == Approx(0.05));
      CHECK(o.size.z() == Approx(0.12));
    }
    for (const ButtonSpec& b : s.buttons) {
      CHECK(b.position.z() >= 0.9);
      CHECK(b.position.z() <= 1.0);
    }
    CHECK_FALSE(s.goal.objects.empty());
  }
}

TEST_CASE("blocks: one blue block is walled in by red ones, the other is free", "[io][scenario]") {
  const Scenario s = load_scenario(test::examples_dir() + "/blocks.json");
  REQUIRE(s.tables.size() == 2);
  int blue = 0, red = 0;
  for (const ObjectSpec& o : s.objects) {
    if (o.color == "blue") ++blue;
    if (o.color == "red") ++red;
  }
  CHECK(blue == 2);
  CHECK(red >= 4);
  // One table empty, every object on the other.
  CHECK(std::all_of(s.objects.begin(), s.objects.end(), [](const ObjectSpec& o) { return o.on == "A"; }));
  const TableSpec& A = *s.find_table("A");
  std::map<std::string, Rect2> fp;
  for (const ObjectSpec& o : s.objects) fp[o.name] = object_footprint(A, o);
  std::vector<Rect2> reds;
  for (const ObjectSpec& o : s.objects)
    if (o.color == "red") reds.push_back(fp[o.name]);
  CHECK(enclosed(fp["blue_1"], reds, 0.06, 0.4));
  CHECK_FALSE(enclosed(fp["blue_2"], reds, 0.06, 0.4));
  CHECK(s.goal.objects.at("blue_1") == "B");
  CHECK(s.goal.objects.at("blue_2") == "B");
}

TEST_CASE("swap: the passage is narrower than the walking volume is wide, fields are wired", "[io][scenario]") {
  const Scenario s = load_scenario(test::examples_dir() + "/swap.json");
  CHECK(s.tables.size() == 2);
  CHECK(s.force_fields.size() == 2);
  CHECK(s.wiring.size() == 2);
  for (const ForceFieldSpec& f : s.force_fields) {
    bool wired = false;
    for (const WiringSpec& w : s.wiring)
      for (const auto& d : w.press_down.disable) wired = wired || d == f.name;
    CHECK(wired);
  }
  const Rect2 south = footprint(*std::find_if(s.obstacles.begin(), s.obstacles.end(), [](auto& o) { return o.name == "wall_mid_south"; }));
  const Rect2 north = footprint(*std::find_if(s.obstacles.begin(), s.obstacles.end(), [](auto& o) { return o.name == "wall_mid_north"; }));
  const double gap = (north.pose.y - north.half.y()) - (south.pose.y + south.half.y());
  // The DRC-HUBO's centred walking box is 0.65 m deep and 0.91 m wide (docs/walking.md): the
  // opening admits it only sideways.
  CHECK(gap == Approx(0.8));
  CHECK(gap < 0.91);  // walking volume width
  CHECK(gap > 0.65);  // walking volume depth: sidestepping fits
  CHECK(s.goal.robot_at_start);
  CHECK(s.goal.force_fields.size() == 2);
  CHECK(s.goal.buttons.size() == 2);
  CHECK(s.objects.size() == 2);
  CHECK(s.goal.objects.at("block_a") == "B");
  CHECK(s.goal.objects.at("block_b") == "A");
}

TEST_CASE("puzzle: the middle button moves the one enabled field across the room", "[io][scenario]") {
  const Scenario s = load_scenario(test::examples_dir() + "/puzzle.json");
  CHECK(s.tables.size() == 3);
  REQUIRE(s.buttons.size() == 1);
  REQUIRE(s.wiring.size() == 1);
  std::map<std::string, bool> on;
  for (const ForceFieldSpec& f : s.force_fields) on[f.name] = f.enabled;
  auto count_on = [&] { return std::count_if(on.begin(), on.end(), [](auto& kv) { return kv.second; }); };
  CHECK(count_on() == 1);
  for (const WiringEffect* e : {&s.wiring[0].press_down, &s.wiring[0].press_release}) {
    for (const auto& n : e->enable) on[n] = true;
    for (const auto& n : e->disable) on[n] = false;
    CHECK(count_on() == 1);
  }
  CHECK(on.at("field_far"));  // back where it started after down + release
  int green = 0;
  for (const ObjectSpec& o : s.objects) green += o.color == "green" && o.on == "far" && s.goal.objects.at(o.name) == "near";
  CHECK(green == 2);
}

TEST_CASE("derived geometry: object world pose and table top", "[io][scenario]") {
  const Scenario s = load_scenario(test::examples_dir() + "/blocks.json");
  const Isometry3 T = object_world_pose(s, *s.find_object("blue_1"));
  CHECK(T.translation().x() == Approx(1.45));
  CHECK(T.translation().y() == Approx(0.2));
  CHECK(T.translation().z() == Approx(0.85 + 0.06));

  TableSpec t{"t", Vector3(1.0, 0.5, 0.8), Pose2{1, 2, pi / 2}};
  const Rect2 top = table_top(t);
  CHECK(top.z == Approx(0.8));
  CHECK(top.contains({1.2, 2.45}));        // 0.45 along the table's own x, which points along +y
  CHECK_FALSE(top.contains({1.45, 2.0}));  // 0.45 along its y: off the 0.25 half width
  ObjectSpec o{"o", Vector3(0.1, 0.1, 0.2), "t", Pose2{0.3, 0.1, 0.0}, "red"};
  const Isometry3 P = object_world_pose(t, o);
  CHECK(P.translation().x() == Approx(0.9));
  CHECK(P.translation().y() == Approx(2.3));
  CHECK(P.translation().z() == Approx(0.9));
  CHECK(supported(t, o.size, o.at));
  CHECK_FALSE(supported(t, o.size, Pose2{0.46, 0, 0}));
}

TEST_CASE("unknown keys are warned about and ignored, never misread", "[io][scenario]") {
  std::string text = slurp(mini_path);
  REQUIRE(parse_scenario(text, "mini").warnings.empty());
  const auto at = text.find("\"color\": \"blue\"");
  REQUIRE(at != std::string::npos);
  text.insert(at, "\"colour\": \"green\", ");
  text.insert(1, "\"version\": 2, ");
  const Scenario s = parse_scenario(text, "mini.json");
  REQUIRE(s.warnings.size() == 2);
  CHECK(s.warnings[0] == "mini.json: version: unknown key ignored");
  CHECK(s.warnings[1] == "mini.json: objects[0].colour: unknown key ignored");
  CHECK(s.find_object("o1")->color == "blue");
}

TEST_CASE("syntax errors are reported by line and column", "[io][scenario]") {
  try {
    (void)parse_scenario("{\n  \"format\": ,\n}", "x.json");
    FAIL_CHECK("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == "x.json");
    CHECK(e.path() == "line 2, column 13");
    CHECK(std::string(e.what()).find("x.json: line 2, column 13: not valid JSON") == 0);
  }
}

TEST_CASE("the robot footprint radius is the caller's choice", "[io][scenario]") {
  std::string text = slurp(mini_path);
  const auto at = text.find("\"start\": [\n      0.0,\n      0.0,");
  REQUIRE(at != std::string::npos);
  text.replace(at, std::string("\"start\": [\n      0.0,\n      0.0,").size(), "\"start\": [0.0, -1.8,");
  CHECK_THROWS_AS(parse_scenario(text, "near_wall"), InputError);
  ScenarioOptions opt;
  opt.robot_radius = 0.15;
  CHECK(parse_scenario(text, "near_wall", opt).robot.start.y == Approx(-1.8));
}

TEST_CASE("a URDF model path is resolved against the scenario's folder", "[io][scenario]") {
  const fs::path dir = fs::temp_directory_path() / "htamp_io_urdf_test";
  fs::create_directories(dir);
  std::string text = slurp(mini_path);
  const auto at = text.find("\"drchubo\"");
  text.replace(at, 9, "\"robots/arm.urdf\"");
  std::ofstream(dir / "s.json") << text;
  CHECK_THROWS_WITH(load_scenario((dir / "s.json").string()), Catch::Contains("robot.model"));
  fs::create_directories(dir / "robots");
  std::ofstream(dir / "robots" / "arm.urdf") << "<robot name=\"arm\"/>";
  const Scenario s = load_scenario((dir / "s.json").string());
  CHECK(s.robot.model == "robots/arm.urdf");
  CHECK(s.robot.model_path == (dir / "robots" / "arm.urdf").string());
  fs::remove_all(dir);
}

TEST_CASE("write_scenario round-trips and is deterministic", "[io][scenario]") {
  for (const char* name : {"blocks", "swap", "puzzle"}) {
    const Scenario s = load_scenario(test::examples_dir() + "/" + name + ".json");
    const std::string a = write_scenario(s);
    const Scenario t = parse_scenario(a, "again");
    CHECK(write_scenario(t) == a);
    CHECK(t.objects.size() == s.objects.size());
    CHECK(t.goal.objects == s.goal.objects);
  }
}

TEST_CASE("validate_scenario checks scenarios built in C++ too", "[io][scenario]") {
  Scenario s = parse_scenario(slurp(mini_path), "mini");
  s.source = "built in code";
  CHECK_NOTHROW(validate_scenario(s));
  s.objects[1].at = s.objects[0].at;
  CHECK_THROWS_WITH(validate_scenario(s), Catch::StartsWith("built in code: objects[1].at"));
}

TEST_CASE("every file of the bad-scenario corpus is rejected naming file and path", "[io][scenario][bad]") {
  // expected_paths.tsv: file -> the JSON path the message must name ("line": not JSON).
  std::map<std::string, std::string> expected;
  std::istringstream tsv(slurp(bad_dir + "/expected_paths.tsv"));
  for (std::string line; std::getline(tsv, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    REQUIRE(tab != std::string::npos);
    expected[line.substr(0, tab)] = line.substr(tab + 1);
  }
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(bad_dir)) {
    if (entry.path().extension() != ".json") continue;
    ++files;
    const std::string name = entry.path().filename().string();
    INFO(name);
    REQUIRE(expected.count(name) == 1);
    const std::string& want = expected[name];
    try {
      (void)load_scenario(entry.path().string());
      FAIL_CHECK("loaded without an error");
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(e.file() == entry.path().string());
      CHECK(std::string(e.what()).find(entry.path().string()) == 0);
      if (want == "line") {
        CHECK(e.path().rfind("line ", 0) == 0);
        CHECK(e.path().find(", column ") != std::string::npos);
      } else {
        CHECK(e.path() == want);
        CHECK(std::string(e.what()).find(want.empty() ? "(document)" : want) != std::string::npos);
      }
      CHECK_FALSE(e.detail().empty());
    }
  }
  CHECK(files == expected.size());
  CHECK(files >= 35);
  // The corpus's base file itself is valid, so each file breaks only its own rule.
  CHECK_NOTHROW(load_scenario(mini_path));
}

TEST_CASE("a file that cannot be read is an InputError", "[io][scenario]") {
  CHECK_THROWS_AS(load_scenario("/nonexistent/htamp/scenario.json"), InputError);
  CHECK_THROWS_AS(load_scenario(std::string(HTAMP_TEST_DATA_DIR)), InputError);
}
