#pragma once
// A plan as one self-contained HTML page that replays it in 3-D (docs/viewer.md): the
// scenario (room, obstacles, tables, blocks, buttons, force fields) and the robot drawn from its
// collision geometry, posed by forward kinematics that the page computes from the robot model it
// embeds. The page's script and style live in detail/replay_page.hpp; three.js is passed in as
// text (the tools embed Debian's libjs-three at build time), so this header reads no file.
//
// Input is plain values only: the scenario, the plan, a ViewerRobot (below) and three.js's source.
// Where the blocks are and which fields are on at each action comes from io::states_along().

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "htamp/io/error.hpp"
#include "htamp/io/plan.hpp"
#include "htamp/io/replay.hpp"
#include "htamp/io/scenario.hpp"

namespace htamp::io {

/// One joint and the rigid body it moves, in the order of a kinematic tree (parents first).
/// The body's frame is parent body * `origin` * motion(axis, q); the root's frame is the plan
/// configuration's `base` (Floating) or the world (Fixed).
struct ViewerBody {
  enum class Type { Floating, Fixed, Revolute, Prismatic };
  std::string name;  ///< the joint's name, as a plan's joint_names spells it
  Type type = Type::Fixed;
  int parent = -1;                        ///< index into ViewerRobot::bodies; -1 only for the root
  PoseArray origin{0, 0, 0, 1, 0, 0, 0};  ///< joint frame in the parent body's frame at q = 0
  std::array<double, 3> axis{0, 0, 1};    ///< unit, joint frame
  double rest = 0;                        ///< position in the walking posture
};

/// A collision shape on a body, centred on its own frame (`origin` in the body frame).
/// Cylinders and capsules run along their local z; a capsule's `length` is its straight part.
struct ViewerShape {
  enum class Kind { Box, Sphere, Cylinder, Capsule, Hull };
  Kind kind = Kind::Box;
  std::size_t body = 0;
  PoseArray origin{0, 0, 0, 1, 0, 0, 0};
  std::array<double, 3> size{0, 0, 0};  ///< box: full extents; sphere: {radius}; cylinder, capsule: {radius, length}
  std::vector<std::array<double, 3>> vertices;  ///< hull only
  std::vector<std::array<int, 3>> faces;        ///< hull only: vertex indices, counter-clockwise seen from outside
  std::string name;
};

/// A named frame fixed on a body (the hands' frames: the plan's hand_pose is one of them).
struct ViewerFrame {
  std::string name;
  std::size_t body = 0;
  PoseArray origin{0, 0, 0, 1, 0, 0, 0};
};

/// What the page needs of a robot: its joint tree, shapes and hand frames, and how it stands
/// when it walks (the walking posture, its root relative to the walking base on the floor).
struct ViewerRobot {
  std::string name;
  std::vector<ViewerBody> bodies;
  std::vector<ViewerShape> shapes;
  std::vector<ViewerFrame> frames;
  std::string left_hand, right_hand;            ///< frame names of the hands
  PoseArray base_T_root{0, 0, 0, 1, 0, 0, 0};   ///< root body relative to the walking base
  std::array<double, 2> foot{0.24, 0.13};       ///< footprint drawn per footstep: length, width
};

struct ReplayHtmlOptions {
  std::string title;  ///< empty: "htamp replay: <scenario>"
};

/// The replay page's embedded data (see docs/viewer.md): robot, scene, actions and the world state
/// before and after every action. Throws InputError when the plan does not fit the scenario.
HTAMP_DECL nlohmann::json replay_data(const Scenario& s, const Plan& p, const ViewerRobot& robot,
                                      const std::string& plan_name = "<plan>");

/// The whole page: one HTML file with three.js, the replay script and the data inline; it loads
/// nothing. `three_js` is the text of three.js r111 (three.min.js).
HTAMP_DECL std::string render_replay_html(const Scenario& s, const Plan& p, const ViewerRobot& robot,
                                          std::string_view three_js, const ReplayHtmlOptions& opt = {},
                                          const std::string& plan_name = "<plan>");

}  // namespace htamp::io

#if HTAMP_HEADER_ONLY
#include "htamp/io/replay_html.ipp"
#endif
