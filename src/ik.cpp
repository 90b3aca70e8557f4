// The ik/ functions that htamp compiles once when HTAMP_SEPARATE_COMPILATION is defined
// (config.hpp): their headers then only declare them.
#define HTAMP_COMPILING_SOURCES
#include "htamp/ik/dls_hierarchy.hpp"
