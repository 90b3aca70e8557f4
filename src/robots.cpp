// The HTAMP_DECL functions of the folders below io/ (config.hpp: compiled once when
// HTAMP_SEPARATE_COMPILATION is defined): the bundled robots (loading their models and link
// geometry, building each Robot, generating its seeds with Algorithm 1, loading a robot by name)
// and what they are built from (kinematics/, collision/, ik/, with their URDF loading). One unit:
// each unit of src/ pays for the headers it includes before its own code, and the robots include
// all of these. Also Algorithm 1 for the spherical leg and arm solvers (both robots' seeds and the
// planner call it; tools/instances/instances.hpp declares it extern).
#include "htamp/robots/bundled.ipp"
#include "htamp/robots/detail/biped_stance.ipp"
#include "htamp/robots/detail/posture.ipp"
#include "htamp/robots/drchubo/model.ipp"
#include "htamp/robots/drchubo/robot.ipp"
#include "htamp/robots/jvrc1/model.ipp"
#include "htamp/robots/jvrc1/robot.ipp"
#include "htamp/collision/convex.ipp"
#include "htamp/collision/qhull_file.ipp"
#include "htamp/collision/robot_geometry.ipp"
#include "htamp/collision/urdf.ipp"
#include "htamp/ik/dls_hierarchy.ipp"
#include "htamp/ik/limb/chain_urdf.ipp"
#include "htamp/kinematics/model.ipp"
#include "htamp/kinematics/urdf.ipp"

#include "htamp/ik/limb/spherical_arm.hpp"
#include "htamp/ik/limb/spherical_leg.hpp"
#include "htamp/ik/whole_body_ik.hpp"

namespace htamp::ik {

template std::optional<VectorX> solve_whole_body_ik_for_grasp<kin::Model, SphericalLegIk, SphericalArmIk>(
    const kin::Model&, const HumanoidLimbs<SphericalLegIk, SphericalArmIk>&, const StanceConstraints&,
    const Eigen::Ref<const VectorX>&, WholeBodyIkData<kin::Model>&, const WholeBodyIkParams&,
    const SelfCollisionCheck&);

}  // namespace htamp::ik
