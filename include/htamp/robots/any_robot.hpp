#pragma once
// The bundled robots' names and the type that holds any one of them, without the robots'
// definitions: a unit that only passes a loaded robot on (to a planner compiled elsewhere)
// includes this instead of robots/bundled.hpp.

#include <array>
#include <string_view>
#include <variant>

namespace htamp::drchubo {
struct Robot;
}
namespace htamp::jvrc1 {
struct Robot;
}

namespace htamp::robots {

/// The names robot.model may give (htamp-scenario/1).
inline constexpr std::array<std::string_view, 2> bundled_names{"drchubo", "jvrc1"};

/// One loaded robot of any bundled kind (complete where robots/bundled.hpp is included).
using AnyRobot = std::variant<drchubo::Robot, jvrc1::Robot>;

}  // namespace htamp::robots
