// The bundled JVRC-1's functions (robots/jvrc1/: loading its model and convex hulls, building the
// Robot, generating its seeds) that htamp compiles once when HTAMP_SEPARATE_COMPILATION is defined
// (config.hpp): their headers then only declare them.
#include "htamp/robots/jvrc1/model.ipp"
#include "htamp/robots/jvrc1/robot.ipp"
