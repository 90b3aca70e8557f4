#pragma once
// Reading and writing htamp-plan/1 files (docs/formats.md) into the values of io/plan.hpp, apart
// from them so that a unit that only uses plans does not compile the JSON reader.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "htamp/io/error.hpp"
#include "htamp/io/plan.hpp"

namespace htamp::io {

// ---------------------------------------------------------------------------------------------
// Writing

HTAMP_DECL nlohmann::ordered_json plan_to_json(const Plan& p);

HTAMP_DECL Plan parse_plan(std::string_view json_text, const std::string& source_name);

/// The plan as htamp-plan/1 text. Same Plan, same bytes. The text is read back before it is
/// returned, so nothing is written that load_plan would refuse (NaN, unknown strategy, ...):
/// such a plan throws InputError naming "<write_plan>" and the JSON path.
HTAMP_DECL std::string write_plan(const Plan& p);

/// Writes the plan to `path` through a temporary file and a rename, so that a failure never
/// leaves a partial plan file behind.
HTAMP_DECL void save_plan(const Plan& p, const std::string& path);

// ---------------------------------------------------------------------------------------------
// Reading

/// Parses and validates plan text (format htamp-plan/1); errors name `source_name` and the JSON path.
HTAMP_DECL Plan parse_plan(std::string_view json_text, const std::string& source_name);

/// Loads and validates a plan file.
HTAMP_DECL Plan load_plan(const std::string& path);

}  // namespace htamp::io

#if HTAMP_HEADER_ONLY
#include "htamp/io/plan_file.ipp"
#endif
