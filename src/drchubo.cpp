// The bundled DRC-HUBO's functions (robots/drchubo/: loading its model, building the Robot,
// generating its seeds) that htamp compiles once when HTAMP_SEPARATE_COMPILATION is defined
// (config.hpp): their headers then only declare them.
#include "htamp/robots/drchubo/model.ipp"
#include "htamp/robots/drchubo/robot.ipp"
