// Scenario 3 of the paper (Fig. 9), composed in code: both green blocks go from the far table to
// the near table. Two walls split the room in three; the button in the middle moves the force
// field from one doorway to the other (exactly one is on), and the hand must be empty to press,
// so each block waits on the middle table while the field is switched. Same problem as
// examples/scenarios/puzzle.json (checked by `example_puzzle --check-file`).
#include "example.hpp"

int main(int argc, char** argv) {
  using namespace htamp;
  using example::block;
  using example::box;
  using example::field;
  io::Scenario s;
  s.name = "puzzle";
  s.description =
      "Paper Fig. 9: move both green blocks from the far table to the near table. Two walls split the room in three; "
      "the button in the middle moves the force field from one doorway to the other (exactly one field is on). The "
      "hand must be empty to press, so each block waits on the middle table while the field is switched.";
  s.robot.model = "drchubo";
  s.robot.start = Pose2{0.0, 0.0, 0.0};
  s.room = {Vector2(-4.0, -2.5), Vector2(4.0, 2.5)};
  const Vector3 wall(0.1, 1.9, 2.0);
  s.obstacles = {box("wall_far_north", wall, Pose2{1.2, 1.55, 0.0}), box("wall_far_south", wall, Pose2{1.2, -1.55, 0.0}),
                 box("wall_near_north", wall, Pose2{-1.2, 1.55, 0.0}),
                 box("wall_near_south", wall, Pose2{-1.2, -1.55, 0.0}),
                 box("pedestal", Vector3(0.3, 0.3, 0.75), Pose2{0.0, -1.0, 0.0})};
  s.tables = {box("far", Vector3(0.6, 1.2, 0.8), Pose2{3.0, 0.0, 0.0}),
              box("middle", Vector3(1.0, 0.6, 0.8), Pose2{0.0, 1.6, 0.0}),
              box("near", Vector3(0.6, 1.2, 0.8), Pose2{-3.0, 0.0, 0.0})};
  s.objects = {block("green_1", "far", -0.15, 0.15, "green"), block("green_2", "far", -0.15, -0.15, "green")};
  s.buttons = {{"switch", Vector3(0.0, -0.9, 0.95), io::ButtonState::Inactive}};
  const Vector3 doorway(0.1, 1.2, 2.0);
  s.force_fields = {field("field_far", doorway, Pose2{1.2, 0.0, 0.0}, true),
                    field("field_near", doorway, Pose2{-1.2, 0.0, 0.0}, false)};
  s.wiring = {{"switch", {{"field_near"}, {"field_far"}}, {{"field_far"}, {"field_near"}}}};
  s.goal.objects = {{"green_1", "near"}, {"green_2", "near"}};
  return example::run(std::move(s), argc, argv);
}
