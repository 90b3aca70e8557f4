#pragma once
// The precompiled header of the project's programs (tools, examples, benchmarks, the instances
// and src/) when the compiler is clang (defined in src/CMakeLists.txt; the test targets' header
// includes it too): the library headers they include between them, parsed and their templates
// instantiated once instead of in each unit. Not with g++, whose precompiled header still compiles
// every inline function's templates in each unit that includes it. With clang a program's unit
// thus sees every library header; g++ builds the library's consumers (tests/install/) without it.
#include <nlohmann/json.hpp>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/humanoid/robot_ref.hpp"
#include "htamp/humanoid/validate.hpp"
#include "htamp/io/plan_file.hpp"
#include "htamp/io/replay_html.hpp"
#include "htamp/io/scenario_file.hpp"
#include "htamp/io/seeds.hpp"
#include "htamp/io/svg.hpp"
#include "htamp/robots/bundled.hpp"
#include "htamp/robots/drchubo/robot.hpp"
#include "htamp/robots/jvrc1/robot.hpp"
