// Fuzz target for the plan loader, io::parse_plan (see README.md here; scripts/fuzz runs it).
// Contract: any text either loads or throws io::InputError. A plan that loads must also write back
// (write_plan re-reads what it writes) and write the same bytes once loaded again. Anything else
// escaping (another exception, a crash, a hang, a sanitizer report) is a bug.
//
// Built with -DHTAMP_FUZZER this is a libFuzzer target. Without it (the test glob builds
// tests/fuzz/*.cpp into test_fuzz) it is a Catch2 test replaying the seed corpus through the body.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "htamp/io/plan_file.hpp"

namespace {

[[noreturn]] void fuzz_fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_plan: %s: %s\n", what, detail.c_str());
  std::abort();
}

int fuzz_one(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  htamp::io::Plan p;
  try {
    p = htamp::io::parse_plan(text, "<fuzz>");
  } catch (const htamp::io::InputError&) {
    return 0;  // the expected outcome for bad input
  }
  std::string once;
  try {
    once = htamp::io::write_plan(p);
    if (htamp::io::write_plan(htamp::io::parse_plan(once, "<fuzz:written>")) != once)
      fuzz_fail("written twice, different bytes", once);
  } catch (const htamp::io::InputError& e) {
    fuzz_fail("a loaded plan does not write and load again", std::string(e.what()) + "\n" + once);
  }
  return 0;
}

}  // namespace

#ifdef HTAMP_FUZZER
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { return fuzz_one(data, size); }
#else
#include <catch2/catch.hpp>

#include "fuzz/replay.hpp"

TEST_CASE("fuzz_plan: the seed corpus replays through the fuzz body", "[fuzz]") {
  CHECK(htamp_fuzz::replay({HTAMP_TEST_DATA_DIR "/plans"}, fuzz_one) >= 5);
}
#endif
