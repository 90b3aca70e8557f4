#pragma once
// Free-function kinematics algorithms over (Model, Data): forward kinematics, frame placements,
// geometric Jacobians, centre of mass and its Jacobian, and the configuration-space operations
// (integrate, difference, limits, sampling).
//
// Conventions (docs/kinematics.md):
// - floating base q = [p (3), quaternion x y z w (4), joints], v = [v_lin (world), omega (world), joint rates];
// - integrate: p += v_lin, R = exp(omega) * R, joints += rates;
// - Jacobians are world-aligned at the point of interest, rows [linear; angular], so that
//   pose_error(T(integrate(q, e v)), T(q)) = e J v + O(e^2).
// The hot paths (forward_kinematics, frame_jacobian, center_of_mass, com_jacobian) allocate nothing
// when Data was built from the same model and the output matrices already have the right size.

#include <algorithm>
#include <cmath>

#include "htamp/config.hpp"
#include "htamp/core/angles.hpp"
#include "htamp/core/random.hpp"
#include "htamp/core/types.hpp"
#include "htamp/kinematics/concepts.hpp"
#include "htamp/kinematics/data.hpp"
#include "htamp/kinematics/floating_base.hpp"
#include "htamp/kinematics/model.hpp"

namespace htamp::kin {

namespace detail {

inline Matrix3 skew(const Vector3& w) {
  Matrix3 S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

/// Unit quaternion exp(omega / 2): the rotation by |omega| about omega.
inline Quaternion quat_exp(const Vector3& omega) {
  const double th = omega.norm();
  const double h = 0.5 * th;
  // sin(h)/th, with its series near 0 to avoid 0/0.
  const double k = th < 1e-8 ? 0.5 - th * th / 48.0 : std::sin(h) / th;
  return Quaternion(std::cos(h), k * omega.x(), k * omega.y(), k * omega.z());
}

/// Rotation vector of a unit quaternion (shortest: angle in [0, pi]).
inline Vector3 quat_log(Quaternion d) {
  if (d.w() < 0) d.coeffs() = -d.coeffs();
  const Vector3 u = d.vec();
  const double s = u.norm();
  if (s < 1e-8) return (2.0 / d.w()) * u;  // 2 atan2(s, w)/s -> 2/w near identity
  return (2.0 * std::atan2(s, d.w()) / s) * u;
}

}  // namespace detail

/// Forward kinematics: the world pose of every joint and named frame at configuration q.
/// Fills data.world_T_joint and data.world_T_frame. q has size nq; a floating base quaternion is
/// normalised on the fly (q is not modified). Allocates nothing.
inline void forward_kinematics(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q) {
  HTAMP_ASSERT(is_consistent(model, data) && q.size() == model.nq());
  const std::vector<Joint>& joints = model.joints();
  Isometry3& root = data.world_T_joint[0];
  if (joints[0].type == JointType::Floating) {
    root.linear() = base_quaternion(q).normalized().toRotationMatrix();
    root.translation() = q.head<3>();
  } else {
    root.setIdentity();
  }
  // Works on the columns of the raw column-major 4x4 storage as 4-vectors (two SIMD packets each):
  // the bottom row [0 0 0 1] of the parent makes the same expressions keep the child's bottom row
  // right. About 3x fewer instructions than Eigen's Isometry3 block products.
  using Col = Eigen::Map<const Eigen::Vector4d, Eigen::Aligned16>;
  using ColOut = Eigen::Map<Eigen::Vector4d, Eigen::Aligned16>;
  const std::vector<detail::FkJoint>& fk = model.fk_joints();
  const auto n = fk.size();
  for (std::size_t i = 1; i < n; ++i) {
    const detail::FkJoint& j = fk[i];
    const double* P = data.world_T_joint[static_cast<std::size_t>(j.parent)].data();
    double* W = data.world_T_joint[i].data();
    const Col p0(P), p1(P + 4), p2(P + 8);
    ColOut(W + 12) = Col(P + 12) + p0 * j.t[0] + p1 * j.t[1] + p2 * j.t[2];
    Eigen::Vector4d c[3];  // world rotation columns of the joint frame at x = 0
    if (j.rotation_identity) {
      c[0] = p0;
      c[1] = p1;
      c[2] = p2;
    } else {
      for (int k = 0; k < 3; ++k) c[k] = p0 * j.R[3 * k] + p1 * j.R[3 * k + 1] + p2 * j.R[3 * k + 2];
    }
    const double x = q[j.idx_q];
    if (j.type == static_cast<std::int8_t>(JointType::Revolute)) {
      if (j.axis_index >= 0) {
        // R * Rot(axis_k, x) only mixes the two columns orthogonal to the axis.
        const double a = j.axis_sign * x;
        const auto [sn, cs] = sin_cos(a);
        const int k = j.axis_index;
        const int k1 = k == 2 ? 0 : k + 1, k2 = k == 0 ? 2 : k - 1;
        ColOut(W + 4 * k) = c[k];
        ColOut(W + 4 * k1) = cs * c[k1] + sn * c[k2];
        ColOut(W + 4 * k2) = cs * c[k2] - sn * c[k1];
      } else {
        const Matrix3 A = Eigen::AngleAxisd(x, Vector3(j.axis[0], j.axis[1], j.axis[2])).toRotationMatrix();
        for (int k = 0; k < 3; ++k) ColOut(W + 4 * k) = c[0] * A(0, k) + c[1] * A(1, k) + c[2] * A(2, k);
      }
    } else {  // prismatic: translate along the joint-frame axis
      for (int k = 0; k < 3; ++k) ColOut(W + 4 * k) = c[k];
      ColOut(W + 12) += x * (c[0] * j.axis[0] + c[1] * j.axis[1] + c[2] * j.axis[2]);
    }
  }
  const std::vector<Frame>& frames = model.frames();
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const Isometry3& w_T_j = data.world_T_joint[static_cast<std::size_t>(frames[f].parent)];
    if (frames[f].identity) {
      data.world_T_frame[f].matrix() = w_T_j.matrix();
    } else {
      Isometry3& w_T_f = data.world_T_frame[f];
      w_T_f.linear() = w_T_j.linear() * frames[f].joint_T_frame.linear();
      w_T_f.translation() = w_T_j.translation() + w_T_j.linear() * frames[f].joint_T_frame.translation();
    }
  }
}

/// The world pose of `frame`. Assumes forward_kinematics(model, data, q).
inline const Isometry3& frame_placement(const Model& model, const Data& data, FrameId frame) {
  HTAMP_ASSERT(frame >= 0 && frame < model.nframes());
  (void)model;
  return data.world_T_frame[static_cast<std::size_t>(frame)];
}

/// The world pose of `frame` at q computed along its own joint chain only (no Data): for a frame a
/// few joints from the root, e.g. a leg's pelvis frame, this is a handful of products where
/// forward_kinematics places every joint. Agrees with forward_kinematics + frame_placement.
inline Isometry3 chain_placement(const Model& model, const Eigen::Ref<const VectorX>& q, FrameId frame) {
  HTAMP_ASSERT(frame >= 0 && frame < model.nframes() && q.size() == model.nq());
  const Frame& f = model.frame(frame);
  Isometry3 acc = f.joint_T_frame;  // joint_T_frame, extended to the left joint by joint
  for (JointId j = f.parent; j >= 0; j = model.joint(j).parent) {
    const Joint& J = model.joint(j);
    Isometry3 local = Isometry3::Identity();
    switch (J.type) {
      case JointType::Floating:
        local.linear() = base_quaternion(q).normalized().toRotationMatrix();
        local.translation() = q.head<3>();
        break;
      case JointType::Fixed:
        break;
      case JointType::Revolute:
        local = J.parent_T_joint * Eigen::AngleAxisd(q[J.idx_q], J.axis);
        break;
      case JointType::Prismatic:
        local = J.parent_T_joint * Eigen::Translation3d(q[J.idx_q] * J.axis);
        break;
    }
    acc = local * acc;
  }
  return acc;
}

/// Geometric Jacobian of `frame` at its origin, world-aligned, rows [linear; angular], 6 x nv,
/// written into J (resized only if it has the wrong size). Assumes forward_kinematics(model, data, q).
/// Reads data only. Allocates nothing when J is already 6 x nv.
inline void frame_jacobian(const Model& model, const Data& data, FrameId frame, Matrix6X& J) {
  HTAMP_ASSERT(is_consistent(model, data) && frame >= 0 && frame < model.nframes());
  if (J.cols() != model.nv()) J.resize(6, model.nv());
  J.setZero();
  const std::vector<Joint>& joints = model.joints();
  const Vector3 p = data.world_T_frame[static_cast<std::size_t>(frame)].translation();
  JointId i = model.frame(frame).parent;
  while (i > 0) {
    const Joint& j = joints[static_cast<std::size_t>(i)];
    const Isometry3& w_T_j = data.world_T_joint[static_cast<std::size_t>(i)];
    const Vector3 a = j.axis_index >= 0 ? Vector3(j.axis_sign * w_T_j.linear().col(j.axis_index))
                                        : Vector3(w_T_j.linear() * j.axis);
    if (j.type == JointType::Revolute) {
      J.col(j.idx_v).head<3>() = a.cross(p - w_T_j.translation());
      J.col(j.idx_v).tail<3>() = a;
    } else {
      J.col(j.idx_v).head<3>() = a;
    }
    i = j.parent;
  }
  if (joints[0].type == JointType::Floating) {
    // d p = v + omega x (p - p_base); d R = [omega] R.
    J.block<3, 3>(0, 0).setIdentity();
    J.block<3, 3>(0, 3) = -detail::skew(p - data.world_T_joint[0].translation());
    J.block<3, 3>(3, 3).setIdentity();
  }
}

/// As above, into data.J; returns it.
inline const Matrix6X& frame_jacobian(const Model& model, Data& data, FrameId frame) {
  frame_jacobian(model, static_cast<const Data&>(data), frame, data.J);
  return data.J;
}

/// Centre of mass in the world from the current joint placements. Assumes forward_kinematics.
/// Fills data.com and data.subtree_mass_com. A massless model gets com = 0.
inline const Vector3& center_of_mass(const Model& model, Data& data) {
  HTAMP_ASSERT(is_consistent(model, data));
  const std::vector<Joint>& joints = model.joints();
  const auto n = joints.size();
  for (std::size_t i = 0; i < n; ++i)
    data.subtree_mass_com[i] = joints[i].body.mass * (data.world_T_joint[i] * joints[i].body.com);
  for (std::size_t i = n; i-- > 1;)
    data.subtree_mass_com[static_cast<std::size_t>(joints[i].parent)] += data.subtree_mass_com[i];
  const double m = model.total_mass();
  data.com = m > 0.0 ? Vector3(data.subtree_mass_com[0] / m) : Vector3::Zero();
  return data.com;
}

/// Runs forward_kinematics(model, data, q), then center_of_mass(model, data).
inline const Vector3& center_of_mass(const Model& model, Data& data, const Eigen::Ref<const VectorX>& q) {
  forward_kinematics(model, data, q);
  return center_of_mass(model, data);
}

/// The CoM Jacobian d com / d v, 3 x nv, into J (resized only if needed). Assumes center_of_mass
/// (which assumes forward_kinematics). Reads data only; allocates nothing when J is 3 x nv.
inline void com_jacobian(const Model& model, const Data& data, Matrix3X& J) {
  HTAMP_ASSERT(is_consistent(model, data));
  if (J.cols() != model.nv()) J.resize(3, model.nv());
  const std::vector<Joint>& joints = model.joints();
  const std::vector<double>& sub_m = model.subtree_mass();
  const double m = model.total_mass();
  if (!(m > 0.0)) {
    J.setZero();
    return;
  }
  const double inv_m = 1.0 / m;
  for (std::size_t i = 1; i < joints.size(); ++i) {
    const Joint& j = joints[i];
    const Isometry3& w_T_j = data.world_T_joint[i];
    const Vector3 a = j.axis_index >= 0 ? Vector3(j.axis_sign * w_T_j.linear().col(j.axis_index))
                                        : Vector3(w_T_j.linear() * j.axis);
    if (j.type == JointType::Revolute)
      J.col(j.idx_v) = inv_m * a.cross(data.subtree_mass_com[i] - sub_m[i] * w_T_j.translation());
    else
      J.col(j.idx_v) = (inv_m * sub_m[i]) * a;
  }
  if (joints[0].type == JointType::Floating) {
    J.block<3, 3>(0, 0).setIdentity();
    J.block<3, 3>(0, 3) = -detail::skew(data.com - data.world_T_joint[0].translation());
  }
}

/// As above, into data.com_jacobian; returns it.
inline const Matrix3X& com_jacobian(const Model& model, Data& data) {
  com_jacobian(model, static_cast<const Data&>(data), data.com_jacobian);
  return data.com_jacobian;
}

/// q_out = q (+) v: base p += v_lin, R = exp(omega) R (quaternion renormalised); joints += rates.
/// q_out may alias q. Does not clamp to limits. Allocates nothing.
inline void integrate(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& v,
                      Eigen::Ref<VectorX> q_out) {
  HTAMP_ASSERT(q.size() == model.nq() && v.size() == model.nv() && q_out.size() == model.nq());
  Index iq = 0, iv = 0;
  if (model.has_floating_base()) {
    const Quaternion r = (detail::quat_exp(v.segment<3>(3)) * base_quaternion(q)).normalized();
    q_out.head<3>() = q.head<3>() + v.head<3>();
    q_out[3] = r.x();
    q_out[4] = r.y();
    q_out[5] = r.z();
    q_out[6] = r.w();
    iq = 7;
    iv = 6;
  }
  const Index n = model.nq() - iq;
  q_out.segment(iq, n) = q.segment(iq, n) + v.segment(iv, n);
}

inline VectorX integrate(const Model& model, const Eigen::Ref<const VectorX>& q, const Eigen::Ref<const VectorX>& v) {
  VectorX out(model.nq());
  integrate(model, q, v, out);
  return out;
}

/// The inverse of integrate: v with integrate(q0, v) = q1 (base rotation: the shortest one).
inline void difference(const Model& model, const Eigen::Ref<const VectorX>& q0, const Eigen::Ref<const VectorX>& q1,
                       Eigen::Ref<VectorX> v_out) {
  HTAMP_ASSERT(q0.size() == model.nq() && q1.size() == model.nq() && v_out.size() == model.nv());
  Index iq = 0, iv = 0;
  if (model.has_floating_base()) {
    const Quaternion r0 = base_quaternion(q0).normalized(), r1 = base_quaternion(q1).normalized();
    v_out.head<3>() = q1.head<3>() - q0.head<3>();
    v_out.segment<3>(3) = detail::quat_log(r1 * r0.conjugate());
    iq = 7;
    iv = 6;
  }
  const Index n = model.nq() - iq;
  v_out.segment(iv, n) = q1.segment(iq, n) - q0.segment(iq, n);
}

inline VectorX difference(const Model& model, const Eigen::Ref<const VectorX>& q0, const Eigen::Ref<const VectorX>& q1) {
  VectorX out(model.nv());
  difference(model, q0, q1, out);
  return out;
}

/// Whether q is a configuration of the model as given (pinocchio::isNormalized's role): the right
/// size, finite, and a floating base's quaternion of unit length within `tolerance`.
inline bool is_configuration(const Model& model, const Eigen::Ref<const VectorX>& q, double tolerance = 1e-6) {
  if (q.size() != model.nq() || !q.allFinite()) return false;
  return !model.has_floating_base() || std::abs(q.segment<4>(3).norm() - 1.0) <= tolerance;
}

/// Clamps every joint coordinate into [lower, upper] and normalises the base quaternion (a zero
/// quaternion becomes the identity).
inline void clamp_to_limits(const Model& model, Eigen::Ref<VectorX> q) {
  HTAMP_CHECK(q.size() == model.nq(), "clamp_to_limits: q has the wrong size");
  Index iq = 0;
  if (model.has_floating_base()) {
    const double n = q.segment<4>(3).norm();
    if (n > 1e-12 && std::isfinite(n))
      q.segment<4>(3) /= n;
    else
      q.segment<4>(3) << 0, 0, 0, 1;
    iq = 7;
  }
  const VectorX& lo = model.lower_limits();
  const VectorX& hi = model.upper_limits();
  for (Index i = iq; i < model.nq(); ++i) q[i] = std::clamp(q[i], lo[i], hi[i]);
}

/// True when every joint coordinate is within [lower - tol, upper + tol].
inline bool within_limits(const Model& model, const Eigen::Ref<const VectorX>& q, double tol = 0.0) {
  if (q.size() != model.nq()) return false;
  const Index iq = model.has_floating_base() ? 7 : 0;
  for (Index i = iq; i < model.nq(); ++i)
    if (!(q[i] >= model.lower_limits()[i] - tol && q[i] <= model.upper_limits()[i] + tol)) return false;
  return true;
}

/// The neutral configuration: base at the origin with identity orientation; each joint at 0, or at
/// the nearest limit when 0 is outside its range.
inline VectorX neutral(const Model& model) {
  VectorX q = VectorX::Zero(model.nq());
  if (model.has_floating_base()) q[6] = 1.0;
  clamp_to_limits(model, q);
  return q;
}

/// A random configuration: each joint uniform in its limits (a joint with an infinite limit is
/// drawn in [-pi, pi]); a floating base uniform in the box [base_lower, base_upper] with a uniformly
/// random orientation.
inline VectorX random_configuration(const Model& model, Rng& rng, const Vector3& base_lower,
                                    const Vector3& base_upper) {
  VectorX q(model.nq());
  Index iq = 0;
  if (model.has_floating_base()) {
    for (int k = 0; k < 3; ++k) q[k] = uniform(rng, base_lower[k], base_upper[k]);
    // Shoemake's uniform unit quaternion.
    const double u1 = uniform01(rng), u2 = uniform01(rng), u3 = uniform01(rng);
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1), t = 2.0 * 3.141592653589793;
    q[3] = a * std::sin(t * u2);
    q[4] = a * std::cos(t * u2);
    q[5] = b * std::sin(t * u3);
    q[6] = b * std::cos(t * u3);
    iq = 7;
  }
  for (Index i = iq; i < model.nq(); ++i) {
    double lo = model.lower_limits()[i], hi = model.upper_limits()[i];
    if (!std::isfinite(lo)) lo = -3.141592653589793;
    if (!std::isfinite(hi)) hi = 3.141592653589793;
    q[i] = uniform(rng, lo, hi);
  }
  return q;
}

/// As above with the base position in [-1, 1]^3.
inline VectorX random_configuration(const Model& model, Rng& rng) {
  return random_configuration(model, rng, Vector3::Constant(-1.0), Vector3::Constant(1.0));
}

static_assert(kinematic_model<Model>, "kin::Model must satisfy kinematic_model");

}  // namespace htamp::kin
