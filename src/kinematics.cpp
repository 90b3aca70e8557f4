// The kinematics/ functions that htamp compiles once when HTAMP_SEPARATE_COMPILATION is defined
// (config.hpp): their headers then only declare them.
#include "htamp/kinematics/model.ipp"
#include "htamp/kinematics/urdf.ipp"
