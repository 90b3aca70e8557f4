#pragma once
// The definitions of kinematics/urdf.hpp's HTAMP_DECL functions (config.hpp: inline through the
// header, or compiled once by src/robots.cpp), and the urdfdom walk they use.
#include "htamp/kinematics/urdf.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string>

namespace htamp::kin {

namespace detail {

/// Collects urdfdom's console_bridge messages while a parse runs, so errors can name the problem.
class UrdfLogCapture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) messages += "; ";
      messages += text;
    }
  }
  std::string messages;
};

inline std::mutex& urdf_log_mutex() {
  static std::mutex m;  // console_bridge's handler is process-global
  return m;
}

inline Isometry3 to_isometry(const urdf::Pose& p) {
  Isometry3 T = Isometry3::Identity();
  T.linear() = Quaternion(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  T.translation() = Vector3(p.position.x, p.position.y, p.position.z);
  return T;
}

/// The link's inertial in the link frame (zero when absent).
inline Inertia link_inertia(const urdf::Link& link) {
  Inertia b;
  if (!link.inertial) return b;
  const urdf::Inertial& in = *link.inertial;
  Matrix3 I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  b.mass = in.mass;
  b.com = Vector3::Zero();
  b.inertia = I;
  return b.expressed_in(to_isometry(in.origin));
}

struct UrdfWalker {
  const std::string& path;
  ModelBuilder& builder;

  [[noreturn]] void fail(const std::string& what) const { throw UrdfError(path + ": " + what); }

  // Adds `link` (whose frame is joint_T_link on the body of `joint`) and everything below it.
  void add(const urdf::Link& link, JointId joint, const Isometry3& joint_T_link) {
    const Inertia b = link_inertia(link);
    if (!(b.mass >= 0.0) || !std::isfinite(b.mass)) fail("link '" + link.name + "' has an invalid mass");
    if (b.mass > 0.0) builder.add_inertia(joint, b.expressed_in(joint_T_link));
    builder.add_frame(link.name, joint, joint_T_link);
    for (const urdf::JointSharedPtr& jp : link.child_joints) {
      const urdf::Joint& uj = *jp;
      urdf::LinkSharedPtr child_link;
      for (const urdf::LinkSharedPtr& c : link.child_links)
        if (c && c->name == uj.child_link_name) child_link = c;
      if (!child_link) fail("joint '" + uj.name + "' has no child link '" + uj.child_link_name + "'");
      const Isometry3 joint_T_origin = joint_T_link * to_isometry(uj.parent_to_joint_origin_transform);
      switch (uj.type) {
        case urdf::Joint::FIXED:
          add(*child_link, joint, joint_T_origin);
          break;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC: {
          const Vector3 axis(uj.axis.x, uj.axis.y, uj.axis.z);
          if (!(axis.norm() > 1e-9)) fail("joint '" + uj.name + "' has a zero axis");
          double lo = -3.141592653589793, hi = 3.141592653589793, vel = infinity;
          if (uj.limits) {
            if (uj.limits->velocity > 0.0) vel = uj.limits->velocity;
            if (uj.type != urdf::Joint::CONTINUOUS) {
              lo = uj.limits->lower;
              hi = uj.limits->upper;
            }
          } else if (uj.type != urdf::Joint::CONTINUOUS) {
            fail("joint '" + uj.name + "' has no <limit>");
          }
          if (!(lo <= hi)) fail("joint '" + uj.name + "' has lower limit > upper limit");
          const JointType t = uj.type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
          const JointId id = builder.add_joint(uj.name, t, joint, joint_T_origin, axis, lo, hi, vel);
          add(*child_link, id, Isometry3::Identity());
          break;
        }
        case urdf::Joint::PLANAR:
          fail("joint '" + uj.name + "' has type planar, which htamp does not support");
        case urdf::Joint::FLOATING:
          fail("joint '" + uj.name + "' has type floating, which htamp does not support (use RootJoint::Floating)");
        default:
          fail("joint '" + uj.name + "' has an unknown type");
      }
    }
  }
};

}  // namespace detail

HTAMP_DECL Model load_urdf(const std::string& path, RootJoint root) {
  std::string xml;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw UrdfError(path + ": cannot open the file");
    std::ostringstream ss;
    ss << in.rdbuf();
    xml = ss.str();
  }
  urdf::ModelInterfaceSharedPtr urdf_model;
  std::string log;
  {
    const std::lock_guard<std::mutex> lock(detail::urdf_log_mutex());
    detail::UrdfLogCapture capture;
    console_bridge::useOutputHandler(&capture);
    try {
      urdf_model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      capture.messages += std::string(capture.messages.empty() ? "" : "; ") + e.what();
      urdf_model.reset();
    } catch (...) {
      urdf_model.reset();
    }
    console_bridge::restorePreviousOutputHandler();
    log = capture.messages;
  }
  if (!urdf_model)
    throw UrdfError(path + ": not a valid URDF (malformed XML or URDF structure)" + (log.empty() ? "" : ": " + log));
  // urdfdom links own their children by shared_ptr, so a cyclic (bad) file leaks the whole tree;
  // cutting the child lists when we are done frees it in every case.
  struct CutCycles {
    urdf::ModelInterface& m;
    ~CutCycles() {
      for (auto& [name, link] : m.links_)
        if (link) {
          link->child_links.clear();
          link->child_joints.clear();
        }
    }
  } cut_cycles{*urdf_model};
  const urdf::LinkConstSharedPtr root_link = urdf_model->getRoot();
  if (!root_link) throw UrdfError(path + ": no root link");

  // Loops: urdfdom keeps the last parent of a link with two; reject it here instead.
  std::map<std::string, std::string> parent_of;
  for (const auto& [name, j] : urdf_model->joints_) {
    if (!j) continue;
    const auto [it, inserted] = parent_of.emplace(j->child_link_name, name);
    if (!inserted)
      throw UrdfError(path + ": link '" + j->child_link_name + "' is the child of two joints ('" + it->second +
                      "' and '" + name + "'): kinematic loops are not supported");
  }

  ModelBuilder builder(root, urdf_model->getName().empty() ? "robot" : urdf_model->getName());
  detail::UrdfWalker walker{path, builder};
  try {
    walker.add(*root_link, 0, Isometry3::Identity());
  } catch (const UrdfError&) {
    throw;
  } catch (const htamp::Error& e) {
    throw UrdfError(path + ": " + e.what());
  }
  if (builder.current().nframes() != static_cast<Index>(urdf_model->links_.size())) {
    std::string missing;
    for (const auto& [name, l] : urdf_model->links_)
      if (!builder.current().has_frame(name)) missing += (missing.empty() ? "'" : ", '") + name + "'";
    throw UrdfError(path + ": links " + missing + " are not connected to the root link '" + root_link->name +
                    "' (a kinematic loop?)");
  }
  return builder.build();
}

}  // namespace htamp::kin
