#pragma once
// The command-line programs' main: no input may crash a program; anything unexpected that escapes
// `run` is reported as bad input (exit status 2), with the program's name.

#include <cstdio>
#include <exception>

namespace htamp::tools {

template <class Run>
int guarded_main(const char* program, Run&& run) {
  try {
    return run();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
    return 2;
  } catch (...) {
    std::fprintf(stderr, "%s: unknown error\n", program);
    return 2;
  }
}

}  // namespace htamp::tools
