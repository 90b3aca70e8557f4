#pragma once
// Folders the tests read from.

#include <string>

namespace htamp::test {

/// examples/scenarios/: the paper's three scenario files.
inline std::string examples_dir() { return std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios"; }

}  // namespace htamp::test
