// test::drchubo_robot(): see drchubo.hpp.
#include "support/drchubo.hpp"

namespace htamp::test {

const drchubo::Robot& drchubo_robot() {
  static const drchubo::Robot robot;
  return robot;
}

}  // namespace htamp::test
