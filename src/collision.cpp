// The collision/ functions that htamp compiles once when HTAMP_SEPARATE_COMPILATION is defined
// (config.hpp): their headers then only declare them.
#include "htamp/collision/convex.ipp"
#include "htamp/collision/qhull_file.ipp"
#include "htamp/collision/robot_geometry.ipp"
#include "htamp/collision/urdf.ipp"
