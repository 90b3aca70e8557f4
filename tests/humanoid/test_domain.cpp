#include <catch2/catch.hpp>

#include "htamp/backends/fcl/backend.hpp"
#include "htamp/humanoid/planner.hpp"
#include "htamp/io/scenario.hpp"
#include "support/drchubo.hpp"

using namespace htamp;

TEST_CASE("the humanoid geometry builds for the blocks scenario", "[humanoid]") {
  const io::Scenario sc = io::load_scenario(std::string(HTAMP_TEST_DATA_DIR) + "/../../examples/scenarios/blocks.json");
  using Geometry = humanoid::HumanoidGeometry<drchubo::Robot, backends::FclBackend>;
  Geometry geo(test::drchubo_robot(), sc, {});
  humanoid::HumanoidDomain<Geometry> domain(geo);
  CHECK(domain.variables().size() == 3 + sc.objects.size() + sc.buttons.size() + sc.force_fields.size());
  CHECK(domain.templates().size() == 6);
}
