// htamp-view SCENARIO.json PLAN.json -o PLAN.html: writes the plan's replay, one self-contained
// HTML page (three.js inline, nothing loaded) that draws the scenario and the robot and plays the
// plan action by action (docs/viewer.md). htamp-plan --html writes the same page.
// Exit status: 0 written, 2 bad input (a file that fails to load, a plan for another scenario,
// a missing -o), with a message naming what is wrong.

#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "htamp/io/error.hpp"
#include "htamp/io/plan_file.hpp"
#include "htamp/io/replay_html.hpp"
#include "htamp/io/scenario_file.hpp"
#include "guarded_main.hpp"
#include "programs.hpp"
#include "three_js.hpp"

namespace {

constexpr const char* usage =
    "usage: htamp-view SCENARIO.json PLAN.json -o PLAN.html\n"
    "Writes the plan's 3-D replay: one HTML file that opens in any browser, with nothing to download.\n"
    "Open it with e.g. `xdg-open PLAN.html`; PLAN.html#action=N&config=K opens at a given moment.\n"
    "Exit status: 0 written, 2 bad input.\n";

[[noreturn]] void bad_input(const std::string& what) {
  std::cerr << "htamp-view: " << what << "\n";
  std::exit(2);
}

int run(int argc, char** argv) {
  std::string scenario_path, plan_path, out;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::cout << usage;
      return 0;
    } else if (a == "-o" || a == "--out") {
      if (i + 1 >= argc) bad_input("option " + a + " needs a file name\n" + usage);
      out = argv[++i];
    } else if (!a.empty() && a[0] == '-') {
      bad_input("unknown option " + a + "\n" + usage);
    } else if (scenario_path.empty()) {
      scenario_path = a;
    } else if (plan_path.empty()) {
      plan_path = a;
    } else {
      bad_input("more than two files given (" + a + ")\n" + usage);
    }
  }
  if (scenario_path.empty() || plan_path.empty()) bad_input("a scenario and a plan file are needed\n" + std::string(usage));
  if (out.empty()) bad_input("no output file given (-o PLAN.html)\n" + std::string(usage));

  htamp::io::Scenario scenario;
  htamp::io::Plan plan;
  try {
    scenario = htamp::io::load_scenario(scenario_path);
    plan = htamp::io::load_plan(plan_path);
  } catch (const htamp::io::InputError& e) {
    bad_input(e.what());
  }
  for (const std::string& w : scenario.warnings) std::cerr << "htamp-view: warning: " << w << "\n";
  for (const std::string& w : plan.warnings) std::cerr << "htamp-view: warning: " << w << "\n";
  if (plan.scenario != scenario.name)
    bad_input(plan_path + ": scenario: the plan is for scenario \"" + plan.scenario + "\", but " + scenario_path +
              " is scenario \"" + scenario.name + "\"");
  if (!plan.solved) std::cerr << "htamp-view: note: the plan is not solved (" << plan.reason << "); the page shows the start\n";

  htamp::io::ViewerRobot robot;
  try {
    robot = htamp::instances::viewer_robot(htamp::instances::load_robot(scenario.robot.model, scenario.robot.model_path));
  } catch (const std::exception& e) {
    bad_input(scenario_path + ": robot.model: " + e.what());
  }
  std::string html;
  try {
    html = htamp::io::render_replay_html(scenario, plan, robot, htamp::tools::three_js(), {}, plan_path);
  } catch (const htamp::io::InputError& e) {
    bad_input(e.what());
  } catch (const std::exception& e) {
    bad_input(plan_path + ": " + e.what());
  }
  // PATH.tmp then rename: a failed run leaves no partial page.
  const std::string tmp = out + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) bad_input(out + ": cannot open for writing");
    f << html;
    if (!f) bad_input(out + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, out, ec);
  if (ec) bad_input(out + ": " + ec.message());
  std::cout << out << ": replay of " << scenario.name << ", " << plan.actions.size() << " actions, "
            << html.size() / 1024 << " KiB\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return htamp::tools::guarded_main("htamp-view", [&] { return run(argc, argv); });
}
