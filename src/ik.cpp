// The ik/ functions that htamp compiles once when HTAMP_SEPARATE_COMPILATION is defined
// (config.hpp): their headers then only declare them.
#include "htamp/ik/dls_hierarchy.ipp"
#include "htamp/ik/limb/chain_urdf.ipp"
