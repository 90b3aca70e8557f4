// The io/ functions that htamp compiles once when HTAMP_SEPARATE_COMPILATION is defined
// (config.hpp): reading and writing the scenario, plan and seed files, the replay of a plan's
// discrete state, the SVG storyboard and the 3-D replay page.
#include "htamp/io/plan_file.ipp"
#include "htamp/io/replay.ipp"
#include "htamp/io/replay_html.ipp"
#include "htamp/io/scenario.ipp"
#include "htamp/io/scenario_file.ipp"
#include "htamp/io/seeds.ipp"
#include "htamp/io/svg.ipp"
