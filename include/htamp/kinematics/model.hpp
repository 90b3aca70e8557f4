#pragma once
// The immutable kinematic tree: joints (a root joint, revolute and prismatic joints), the rigid body
// each joint moves (fixed URDF joints are merged into their parent body), limits and named frames.
// Built once by a ModelBuilder (or load_urdf) and never changed afterwards; everything an algorithm
// writes lives in kin::Data (data.hpp).

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "htamp/config.hpp"
#include "htamp/core/types.hpp"

namespace htamp::kin {

using JointId = Index;
using FrameId = Index;

/// Kinds of joint. A Model's joint 0 is its root: Floating (7 q, 6 v) or Fixed (0 q, 0 v). Every
/// other joint is Revolute or Prismatic (1 q, 1 v); fixed URDF joints never appear as joints, their
/// child links are merged into the parent body and kept as frames.
enum class JointType : std::uint8_t { Floating, Fixed, Revolute, Prismatic };

/// How the tree is attached to the world.
enum class RootJoint : std::uint8_t { Floating, Fixed };

inline constexpr double infinity = std::numeric_limits<double>::infinity();

/// Mass properties of a rigid body, expressed in some frame B: mass, centre of mass in B and the
/// rotational inertia about the centre of mass with axes of B.
struct Inertia {
  double mass = 0.0;
  Vector3 com = Vector3::Zero();
  Matrix3 inertia = Matrix3::Zero();

  /// The same body expressed in frame A, given a_T_b.
  Inertia expressed_in(const Isometry3& a_T_b) const {
    return {mass, a_T_b * com, a_T_b.linear() * inertia * a_T_b.linear().transpose()};
  }
  /// The union of two bodies given in the same frame (parallel-axis theorem).
  friend Inertia operator+(const Inertia& a, const Inertia& b) {
    Inertia r;
    r.mass = a.mass + b.mass;
    if (r.mass <= 0.0) return r;
    r.com = (a.mass * a.com + b.mass * b.com) / r.mass;
    const auto shifted = [&](const Inertia& x) {
      const Vector3 d = x.com - r.com;
      return Matrix3(x.inertia + x.mass * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose()));
    };
    r.inertia = shifted(a) + shifted(b);
    return r;
  }
};

/// One joint and the body it moves. The joint frame is placed at parent_T_joint in the parent
/// joint's frame when the joint coordinate is 0; a revolute joint then rotates its frame about
/// `axis` (unit, joint frame) and a prismatic joint translates it along `axis`.
struct Joint {
  std::string name;
  JointType type = JointType::Fixed;
  JointId parent = -1;  ///< -1 for the root; otherwise a smaller id (topological order)
  Isometry3 parent_T_joint = Isometry3::Identity();
  Vector3 axis = Vector3::UnitZ();
  Index idx_q = 0, idx_v = 0;  ///< first coordinate in q and in v
  Index nq = 0, nv = 0;        ///< coordinates this joint owns
  double lower = -infinity, upper = infinity;  ///< position limits (1-dof joints)
  double velocity = infinity;                  ///< velocity limit (1-dof joints)
  Inertia body;  ///< mass properties of the moved body, in the joint frame
  /// 0, 1, 2 when axis is exactly +-x, +-y, +-z (a fast path in forward kinematics), else -1.
  int axis_index = -1;
  double axis_sign = 1.0;
};

namespace detail {
/// What forward kinematics reads per joint, packed (one or two cache lines) so the FK loop streams
/// through it. Built from the Joint list by ModelBuilder::build().
struct alignas(64) FkJoint {
  double R[9];  ///< parent_T_joint rotation, column-major
  double t[3];  ///< parent_T_joint translation
  double axis[3];
  double axis_sign;
  std::int32_t parent;
  std::int32_t idx_q;
  std::int8_t type;        ///< JointType
  std::int8_t axis_index;  ///< as Joint::axis_index
  bool rotation_identity;  ///< parent_T_joint has no rotation (most URDF joints)
};
}  // namespace detail

/// A named frame rigidly attached to a joint's body.
struct Frame {
  std::string name;
  JointId parent = 0;
  Isometry3 joint_T_frame = Isometry3::Identity();
  bool identity = true;  ///< joint_T_frame is exactly the identity (forward kinematics copies)
};

class Data;

/// The kinematic tree. Immutable: only ModelBuilder makes one.
/// Configuration layout: with a floating base q = [px, py, pz, qx, qy, qz, qw, joints...] and
/// v = [linear velocity (world), angular velocity (world), joint rates...]; with a fixed base
/// q = v-layout = [joints...]. Joints appear in q in joint-id order (depth first from the root).
class Model {
 public:
  using Data = kin::Data;

  /// An empty model (no joints); only useful as a placeholder to assign a built one to.
  Model() = default;

  Index nq() const noexcept { return nq_; }
  Index nv() const noexcept { return nv_; }
  /// Joints including the root joint 0.
  Index njoints() const noexcept { return static_cast<Index>(joints_.size()); }
  Index nframes() const noexcept { return static_cast<Index>(frames_.size()); }
  bool has_floating_base() const noexcept {
    return !joints_.empty() && joints_[0].type == JointType::Floating;
  }
  const std::string& name() const noexcept { return name_; }

  const std::vector<Joint>& joints() const noexcept { return joints_; }
  const Joint& joint(JointId j) const { return joints_[static_cast<std::size_t>(j)]; }
  const std::vector<Frame>& frames() const noexcept { return frames_; }
  const Frame& frame(FrameId f) const { return frames_[static_cast<std::size_t>(f)]; }

  bool has_joint(std::string_view name) const { return joint_ids_.find(name) != joint_ids_.end(); }
  /// Throws htamp::Error when there is no joint of that name.
  JointId joint_id(std::string_view name) const {
    const auto it = joint_ids_.find(name);
    HTAMP_CHECK(it != joint_ids_.end(), "kin::Model '" + name_ + "': no joint '" + std::string(name) + "'");
    return it->second;
  }
  bool has_frame(std::string_view name) const { return frame_ids_.find(name) != frame_ids_.end(); }
  /// Every URDF link is a frame of its link name. Throws htamp::Error when absent.
  FrameId frame_id(std::string_view name) const {
    const auto it = frame_ids_.find(name);
    HTAMP_CHECK(it != frame_ids_.end(), "kin::Model '" + name_ + "': no frame '" + std::string(name) + "'");
    return it->second;
  }
  /// Index into q of a 1-dof joint given by name.
  Index idx_q(std::string_view joint_name) const { return joint(joint_id(joint_name)).idx_q; }
  Index idx_v(std::string_view joint_name) const { return joint(joint_id(joint_name)).idx_v; }

  /// Position limits per q coordinate (size nq). Unlimited coordinates (base position and
  /// quaternion) are -inf / +inf.
  const VectorX& lower_limits() const noexcept { return lower_; }
  const VectorX& upper_limits() const noexcept { return upper_; }
  /// Velocity limits per v coordinate (size nv); +inf for the floating base.
  const VectorX& velocity_limits() const noexcept { return velocity_; }

  double total_mass() const noexcept { return total_mass_; }
  /// Mass of the subtree rooted at each joint (the joint's body and all its descendants).
  const std::vector<double>& subtree_mass() const noexcept { return subtree_mass_; }

 private:
  friend class ModelBuilder;

  std::string name_;
  std::vector<Joint> joints_;
  std::vector<Frame> frames_;
  std::map<std::string, JointId, std::less<>> joint_ids_;
  std::map<std::string, FrameId, std::less<>> frame_ids_;
  Index nq_ = 0, nv_ = 0;
  VectorX lower_, upper_, velocity_;
  double total_mass_ = 0.0;
  std::vector<double> subtree_mass_;

 public:
  /// Packed per-joint data for forward kinematics (implementation detail; index = joint id).
  const std::vector<detail::FkJoint>& fk_joints() const noexcept { return fk_; }

 private:
  std::vector<detail::FkJoint> fk_;
};

/// Builds a Model joint by joint. Joints must be added parent first (ids are handed out in order,
/// so a joint's parent id is always smaller than its own). Checks its input and throws htamp::Error.
class ModelBuilder {
 public:
  /// A new tree whose root joint (id 0) is floating or fixed.
  explicit ModelBuilder(RootJoint root, std::string model_name = "model",
                        std::string root_joint_name = "root_joint");
  /// Continues from an existing model (e.g. to add frames to a loaded URDF).
  explicit ModelBuilder(Model model) : m_(std::move(model)) {}

  /// Adds a Revolute or Prismatic joint; returns its id. `axis` need not be unit but must be
  /// nonzero. Limits: lower <= upper.
  JointId add_joint(std::string name, JointType type, JointId parent, const Isometry3& parent_T_joint,
                    const Vector3& axis, double lower, double upper, double velocity = infinity);

  /// Adds mass properties (given in the joint frame) to the body of `joint`.
  void add_inertia(JointId joint, const Inertia& body_in_joint_frame);

  /// Adds a named frame on the body of `joint`.
  FrameId add_frame(std::string name, JointId joint, const Isometry3& joint_T_frame = Isometry3::Identity());
  /// Adds a frame placed relative to an existing frame: base_T_frame in `base`'s coordinates.
  FrameId add_frame_relative(std::string name, FrameId base, const Isometry3& base_T_frame);

  const Model& current() const noexcept { return m_; }

  /// The finished model (limits vectors, subtree masses computed here).
  Model build() const;

 private:
  JointId push_joint(Joint j);

  Model m_;
};

}  // namespace htamp::kin

#if HTAMP_HEADER_ONLY
#include "htamp/kinematics/model.ipp"
#endif
