// Scenario 2 of the paper (Fig. 8), composed in code: swap the blocks of tables A and B, then
// leave the room as found (robot at its start, fields and buttons as they were): non-monotonic.
// The wall's only opening (0.8 m) is narrower than the walking volume is wide (0.91 m), so the
// robot sidesteps through it; gate_b closes the only way to table B, field_niche an empty dead
// end. Same problem as examples/scenarios/swap.json (checked by `example_swap --check-file`).
#include "example.hpp"

int main(int argc, char** argv) {
  using namespace htamp;
  using example::block;
  using example::box;
  using example::field;
  io::Scenario s;
  s.name = "swap";
  s.description =
      "Paper Fig. 8: swap the blocks of tables A and B, then leave the room as found (robot at its start, fields and "
      "buttons in their start states). A wall splits the room; its only opening is 0.8 m wide, narrower than the "
      "0.91 m wide walking volume (0.65 m deep), so the robot sidesteps through it. Field gate_b closes the only way "
      "to table B (switch_b opens it); field_niche closes an empty dead end (switch_niche).";
  s.robot.model = "drchubo";
  s.robot.start = Pose2{-1.5, 0.0, 0.0};
  s.room = {Vector2(-3.0, -2.5), Vector2(3.0, 2.5)};
  s.obstacles = {box("wall_mid_south", Vector3(0.1, 2.1, 2.0), Pose2{0.0, -1.45, 0.0}),
                 box("wall_mid_north", Vector3(0.1, 2.1, 2.0), Pose2{0.0, 1.45, 0.0}),
                 box("wall_east_west_part", Vector3(1.45, 0.1, 2.0), Pose2{0.775, 0.6, 0.0}),
                 box("wall_east_east_part", Vector3(0.5, 0.1, 2.0), Pose2{2.75, 0.6, 0.0}),
                 box("wall_niche", Vector3(0.1, 1.1, 2.0), Pose2{-1.6, -1.95, 0.0}),
                 box("pedestal_b", Vector3(0.3, 0.3, 0.75), Pose2{1.2, -2.1, 0.0}),
                 box("pedestal_niche", Vector3(0.3, 0.3, 0.75), Pose2{-0.8, -2.1, 0.0})};
  s.tables = {box("A", Vector3(1.0, 0.6, 0.85), Pose2{-2.0, 1.8, 0.0}),
              box("B", Vector3(1.0, 0.6, 0.85), Pose2{2.0, 1.8, 0.0})};
  s.objects = {block("block_a", "A", 0.0, -0.15, "blue"), block("block_b", "B", 0.0, -0.15, "red")};
  s.buttons = {{"switch_b", Vector3(1.2, -2.0, 0.95), io::ButtonState::Inactive},
               {"switch_niche", Vector3(-0.8, -2.0, 0.95), io::ButtonState::Inactive}};
  s.force_fields = {field("gate_b", Vector3(1.0, 0.1, 2.0), Pose2{2.0, 0.6, 0.0}, true),
                    field("field_niche", Vector3(1.35, 0.1, 2.0), Pose2{-2.325, -1.4, 0.0}, true)};
  s.wiring = {{"switch_b", {{}, {"gate_b"}}, {{"gate_b"}, {}}},
              {"switch_niche", {{}, {"field_niche"}}, {{"field_niche"}, {}}}};
  s.goal.objects = {{"block_a", "B"}, {"block_b", "A"}};
  s.goal.robot_at_start = true;
  s.goal.force_fields = {{"gate_b", true}, {"field_niche", true}};
  s.goal.buttons = {{"switch_b", io::ButtonState::Inactive}, {"switch_niche", io::ButtonState::Inactive}};
  return example::run(std::move(s), argc, argv);
}
