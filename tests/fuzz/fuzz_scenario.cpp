// Fuzz target for the scenario loader, io::parse_scenario (see README.md here; scripts/fuzz runs it).
// Contract: any text either loads or throws io::InputError. A scenario that loads must also write
// back, load again and write the same bytes, and draw. Anything else escaping (another exception,
// a crash, a hang, a sanitizer report) is a bug.
//
// Built with -DHTAMP_FUZZER this is a libFuzzer target. Without it (the test glob builds
// tests/fuzz/*.cpp into test_fuzz) it is a Catch2 test replaying the seed corpus through the body.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <string_view>

#include "htamp/io/scenario_file.hpp"
#include "htamp/io/svg.hpp"

namespace {

[[noreturn]] void fuzz_fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_scenario: %s: %s\n", what, detail.c_str());
  std::abort();
}

int fuzz_one(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  htamp::io::Scenario s;
  try {
    s = htamp::io::parse_scenario(text, "<fuzz>");
  } catch (const htamp::io::InputError&) {
    return 0;  // the expected outcome for bad input
  }
  std::string once;
  try {
    once = htamp::io::write_scenario(s);
    const htamp::io::Scenario again = htamp::io::parse_scenario(once, "<fuzz:written>");
    if (htamp::io::write_scenario(again) != once) fuzz_fail("written twice, different bytes", once);
    (void)htamp::io::render_scenario_svg(s);
  } catch (const htamp::io::InputError& e) {
    fuzz_fail("a loaded scenario does not load again once written", std::string(e.what()) + "\n" + once);
  }
  return 0;
}

}  // namespace

#ifdef HTAMP_FUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { return fuzz_one(data, size); }
#else
#include <catch2/catch.hpp>

#include "fuzz/replay.hpp"

TEST_CASE("fuzz_scenario: the seed corpus replays through the fuzz body", "[fuzz]") {
  const auto n = htamp_fuzz::replay({HTAMP_TEST_DATA_DIR "/../../examples/scenarios", HTAMP_TEST_DATA_DIR "/bad/scenario"},
                                    fuzz_one);
  CHECK(n > 10);
}
#endif
