// The robots/ functions shared by the bundled robots (robots/detail/) and the loading by name
// (robots/bundled.hpp) that htamp compiles once when HTAMP_SEPARATE_COMPILATION is defined
// (config.hpp): their headers then only declare them. Each robot has its own unit
// (drchubo.cpp, jvrc1.cpp), so that they compile in parallel.
#include "htamp/robots/bundled.ipp"
#include "htamp/robots/detail/biped_stance.ipp"
#include "htamp/robots/detail/posture.ipp"
