#pragma once
// Everything of htamp's kinematics: Model/ModelBuilder, Data, the algorithms and the kinematic_model
// concept; Eigen only. URDF loading (urdfdom) is kinematics/urdf.hpp, the htamp::urdf component.

#include "htamp/kinematics/algorithms.hpp"
#include "htamp/kinematics/concepts.hpp"
#include "htamp/kinematics/data.hpp"
#include "htamp/kinematics/model.hpp"
