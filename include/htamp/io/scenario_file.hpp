#pragma once
// Reading and writing htamp-scenario/1 files (docs/formats.md) into the values of io/scenario.hpp,
// apart from them so that a unit that only uses scenarios does not compile the JSON reader.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "htamp/io/error.hpp"
#include "htamp/io/scenario.hpp"

namespace htamp::io {

// ---------------------------------------------------------------------------------------------
// Reading

/// Whether robot.model `m` names a bundled robot (a bare word) rather than a URDF file's path.
inline bool is_robot_name(std::string_view m) {
  if (m.empty()) return false;
  for (const char c : m)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-'))
      return false;
  return true;
}

/// Parses and validates scenario text. `source_name` names it in messages (usually the file path);
/// a URDF model path is resolved against its folder.
HTAMP_DECL Scenario parse_scenario(std::string_view json_text, const std::string& source_name,
                                   const ScenarioOptions& opt = {});

/// Reads the whole file; a file that cannot be read is an InputError too.
HTAMP_DECL std::string read_text_file(const std::string& path);

/// Loads and validates a scenario file (format htamp-scenario/1).
HTAMP_DECL Scenario load_scenario(const std::string& path, const ScenarioOptions& opt = {});

// ---------------------------------------------------------------------------------------------
// Writing (for scenarios composed in C++): key order as in the spec, deterministic.

HTAMP_DECL nlohmann::ordered_json scenario_to_json(const Scenario& s);

/// The scenario as htamp-scenario/1 text; same Scenario, same bytes.
HTAMP_DECL std::string write_scenario(const Scenario& s);

}  // namespace htamp::io

#if HTAMP_HEADER_ONLY
#include "htamp/io/scenario_file.ipp"
#endif
