#pragma once
// What the file formats accept at most: input beyond these is corrupt, refused by the readers
// (json_reader.hpp) and by the checks of the values (io/scenario.hpp).

#include <cstddef>

namespace htamp::io::detail {

/// Lengths and coordinates beyond this (metres) are treated as corrupt input, not as a room.
inline constexpr double max_magnitude = 1.0e4;
/// Angles beyond this (radians) are corrupt input; smaller ones are wrapped.
inline constexpr double max_angle = 1.0e3;
/// Deeper nesting than any of our formats needs is refused before it can cost stack or time.
inline constexpr std::size_t max_depth = 64;

}  // namespace htamp::io::detail
