// Scenario 1 of the paper (Fig. 7), composed in code: two tables, one empty and one covered in
// blocks; both blue blocks go to the empty table. blue_1 stands in a cross of red blocks 8 cm
// apart, so no hand reaches it until a red block has been moved. Same problem as
// examples/scenarios/blocks.json (checked by `example_blocks --check-file`).
#include "example.hpp"

int main(int argc, char** argv) {
  using namespace htamp;
  using example::block;
  using example::box;
  io::Scenario s;
  s.name = "blocks";
  s.description =
      "Paper Fig. 7: two tables, one empty and one covered in blocks. Move both blue blocks to the empty table B. "
      "blue_1 stands in a cross of red blocks 8 cm apart (centre to centre), so no hand approach reaches it until "
      "a red block has been moved.";
  s.robot.hand = io::Side::left;
  s.robot.model = "drchubo";
  s.robot.start = Pose2{0.0, 0.0, 0.0};
  s.room = {Vector2(-3.0, -2.5), Vector2(3.0, 2.5)};
  s.tables = {box("A", Vector3(0.6, 1.2, 0.85), Pose2{1.6, 0.0, 0.0}),
              box("B", Vector3(0.6, 1.2, 0.85), Pose2{-1.6, 0.0, 0.0})};
  s.objects = {block("blue_1", "A", -0.15, 0.2, "blue"),  block("red_1", "A", -0.23, 0.2, "red"),
               block("red_2", "A", -0.07, 0.2, "red"),    block("red_3", "A", -0.15, 0.28, "red"),
               block("red_4", "A", -0.15, 0.12, "red"),   block("blue_2", "A", -0.15, -0.25, "blue"),
               block("red_5", "A", -0.05, -0.25, "red"),  block("red_6", "A", 0.1, -0.05, "red")};
  s.goal.objects = {{"blue_1", "B"}, {"blue_2", "B"}};
  return example::run(std::move(s), argc, argv);
}
