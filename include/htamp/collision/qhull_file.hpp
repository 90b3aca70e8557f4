#pragma once
// Reading a convex hull from a text file in qhull's `o` output format.

#include <array>
#include <string>
#include <vector>

#include "htamp/collision/convex.hpp"
#include "htamp/config.hpp"

namespace htamp::collision {

/// Reads a hull written by qhull's `o` output, as robot descriptions ship them (`<link>-ch.txt`): a line
/// with the dimension 3, a line "V F E", V lines "x y z", then F lines "3 i j k"; what follows
/// (qhull's own summary) is ignored. Throws htamp::Error naming the file and what is wrong.
HTAMP_DECL Convex read_qhull_hull(const std::string& path);

}  // namespace htamp::collision

#if HTAMP_HEADER_ONLY
#include "htamp/collision/qhull_file.ipp"
#endif
