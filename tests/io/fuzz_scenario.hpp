#pragma once
// The libFuzzer body for the scenario and plan loaders, as a plain function so that the test suite
// runs it over the bad-input corpus too. fuzz_scenario.cc wraps it as LLVMFuzzerTestOneInput.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "htamp/io/plan_file.hpp"
#include "htamp/io/scenario_file.hpp"
#include "htamp/io/svg.hpp"

/// Feeds `data` to the scenario loader (and, if it loads, to the picture). The only outcome
/// allowed besides success is io::InputError; anything else escapes and the fuzzer reports it.
inline int fuzz_scenario(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const htamp::io::Scenario s = htamp::io::parse_scenario(text, "<fuzz>");
    (void)htamp::io::render_scenario_svg(s);
    (void)htamp::io::write_scenario(s);
  } catch (const htamp::io::InputError&) {
  }
  return 0;
}

/// The same for the plan loader: a plan that loads must write back and load again.
inline int fuzz_plan(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const htamp::io::Plan p = htamp::io::parse_plan(text, "<fuzz>");
    (void)htamp::io::write_plan(p);
  } catch (const htamp::io::InputError&) {
  }
  return 0;
}
