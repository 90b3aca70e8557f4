#pragma once
// Reading a limb chain straight from a parsed URDF (urdfdom): the htamp::urdf component.

#include <span>
#include <string>
#include <string_view>

#include <urdf_model/model.h>

#include "htamp/config.hpp"
#include "htamp/ik/limb/chain.hpp"

namespace htamp::ik {

/// Reads a limb from a parsed URDF: `joint_names` in order from `base_link`, each joint revolute
/// and the child of the previous one's child link; the tip frame is `last_T_tip` in the last
/// joint's child link. Throws htamp::Error naming the joint when the chain is not like that.
HTAMP_DECL LimbChain limb_chain_from_urdf(const urdf::ModelInterface& urdf, std::string_view base_link,
                                          std::span<const std::string_view> joint_names,
                                          std::string_view tip_frame, const Isometry3& last_T_tip);

}  // namespace htamp::ik

#if HTAMP_HEADER_ONLY
#include "htamp/ik/limb/chain_urdf.ipp"
#endif
