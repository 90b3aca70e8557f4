#pragma once
// A plan drawn as an SVG storyboard, top-down, one panel per stage like the paper's Figs. 7-9:
// "start", then one panel per pick / place / press (with the walking that led to it), then the
// walking after the last of them. Each panel shows the room, obstacles, tables, blocks in their
// colours, force fields (enabled hatched, disabled dashed), buttons (active filled), the routes
// walked in that stage, the stance(s) and the footsteps (left and right in distinct colours).
// Output is deterministic: fixed-precision numbers via std::to_chars, no locale, no clock.

#include <string>
#include <string_view>
#include <vector>

#include "htamp/io/plan.hpp"
#include "htamp/io/replay.hpp"
#include "htamp/io/scenario.hpp"

namespace htamp::io {

struct SvgOptions {
  double panel_width_px = 520;  ///< width of one panel's drawing area
  std::size_t columns = 3;      ///< panels per row
  bool legend = true;
  double fallback_robot_radius = 0.35;  ///< stance circle when the plan has no walking geometry
  double foot_length = 0.24, foot_width = 0.13;
  std::string header;  ///< the line above the panels; empty: scenario name, outcome, strategy, seed
};

/// One panel: the actions it covers and the state it shows (after its last action).
struct Stage {
  std::string title;
  std::vector<std::size_t> actions;
  std::size_t state = 0;  ///< index into states_along(): 0 = start
};

/// Groups a plan's actions into storyboard stages (see the file comment).
HTAMP_DECL std::vector<Stage> plan_stages(const Plan& p);

/// Draws `plan` over `scenario` as an SVG storyboard. Throws InputError if the plan names
/// things the scenario does not have (see apply_action).
HTAMP_DECL std::string render_svg(const Scenario& sc, const Plan& plan, const SvgOptions& opt = {});

/// Only the start panel: a picture of a scenario file, for checking a layout.
HTAMP_DECL std::string render_scenario_svg(const Scenario& sc, SvgOptions opt = {});

}  // namespace htamp::io

#if HTAMP_HEADER_ONLY
#include "htamp/io/svg.ipp"
#endif
