// The bundled robots' HTAMP_DECL functions (loading their models and link geometry, building each
// Robot, generating its seeds with Algorithm 1, loading a robot by name), compiled once when
// HTAMP_SEPARATE_COMPILATION is defined (config.hpp). Both robots in one unit: they instantiate
// the same IK and include the same headers.
#include "htamp/robots/bundled.ipp"
#include "htamp/robots/detail/biped_stance.ipp"
#include "htamp/robots/detail/posture.ipp"
#include "htamp/robots/drchubo/model.ipp"
#include "htamp/robots/drchubo/robot.ipp"
#include "htamp/robots/jvrc1/model.ipp"
#include "htamp/robots/jvrc1/robot.ipp"
