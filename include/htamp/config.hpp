#pragma once
// The only macro file of htamp.

#include <stdexcept>
#include <string>

/// HTAMP_CHECK(cond, msg): a precondition that holds for valid input; throws htamp::Error otherwise.
/// It stays on in Release builds: it guards user input at API boundaries, never hot inner loops.
#define HTAMP_CHECK(cond, msg)                                                        \
  do {                                                                                \
    if (!(cond)) throw ::htamp::Error(std::string("htamp: ") + (msg));                \
  } while (false)

#ifndef NDEBUG
#define HTAMP_ASSERT(cond) HTAMP_CHECK(cond, "internal assertion failed: " #cond)
#else
#define HTAMP_ASSERT(cond) ((void)0)
#endif

/// Separate compilation (the project's own programs and tests; a user may do the same): a heavy
/// non-template function is declared HTAMP_DECL in its header and defined in the `.ipp` file beside
/// it. By default (HTAMP_HEADER_ONLY) the header includes its `.ipp` and the function is inline. With
/// HTAMP_SEPARATE_COMPILATION defined the header only declares it, and one unit of src/ includes
/// the `.ipp` and compiles it once. Why: a non-template inline function's body instantiates the
/// Eigen and JSON templates it uses in every unit that includes its header, called or not
/// (DlsHierarchy: 6.5 s of GCC per unit).
#ifdef HTAMP_SEPARATE_COMPILATION
#define HTAMP_DECL
#define HTAMP_HEADER_ONLY 0
#else
#define HTAMP_DECL inline
#define HTAMP_HEADER_ONLY 1
#endif

namespace htamp {
/// Every error htamp throws is an htamp::Error (or derives from it).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
}  // namespace htamp
