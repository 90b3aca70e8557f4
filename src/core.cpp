// The HTAMP_DECL functions of the folders below the robots (kinematics/, collision/, ik/, with their
// URDF loading), compiled once when HTAMP_SEPARATE_COMPILATION is defined (config.hpp): their
// headers then only declare them. One unit for the three: each unit of src/ pays for the headers
// it includes before its own code.
#include "htamp/collision/convex.ipp"
#include "htamp/collision/qhull_file.ipp"
#include "htamp/collision/robot_geometry.ipp"
#include "htamp/collision/urdf.ipp"
#include "htamp/ik/dls_hierarchy.ipp"
#include "htamp/ik/limb/chain_urdf.ipp"
#include "htamp/kinematics/model.ipp"
#include "htamp/kinematics/urdf.ipp"
