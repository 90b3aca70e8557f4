// Algorithm 2 and the seed store on the DRC-HUBO: free feet, seeds picked by height, persisted,
// corrupt seed files rejected with the file's name.

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "drchubo_fixture.hpp"
#include "htamp/io/seeds.hpp"

using namespace htamp;
using htamp::ik_test::DrcHubo;

using htamp::ik_test::robot;

namespace {
const ik::SeedStore& seeds() {
  static const ik::SeedStore s = ik_test::drchubo_seeds(robot());
  return s;
}
}  // namespace

TEST_CASE("Bundled DRC-HUBO seeds: both hands, 0.6 to 1.1 m, each a valid stance", "[ik][seeds]") {
  const DrcHubo& r = robot();
  REQUIRE(seeds().size() == 12);
  kin::Data kd(r.model);
  for (const ik::Seed& s : seeds().seeds()) {
    INFO(s.name);
    ik::StanceConstraints c = r.free_feet();
    CHECK(ik::check_stance_constraints(r.model, kd, c, s.q).ok());
  }
  // Ranking: a target at 0.62 m picks a 0.60 m seed of the right hand first.
  Isometry3 T = r.frame_at(seeds().find("right_0.60")->q, r.r_palm);
  T.translation() += Vector3(0.3, -0.2, 0.02);
  const auto ranked = seeds().ranked(r.model, kd, "r_palm", T);
  REQUIRE(ranked.size() == 6);
  CHECK(ranked.front()->name == "right_0.60");
}

TEST_CASE("Alg. 2 with free feet: grasps all around, every result passes the check", "[ik][alg2]") {
  const DrcHubo& r = robot();
  ik::WholeBodyIkData<kin::Model> d(r.model);
  kin::Data kd(r.model);
  Rng rng(11);
  const Isometry3 planar_T_palm =
      planar_of(r.frame_at(r.stance, r.pelvis)).to_isometry().inverse() * r.frame_at(r.stance, r.r_palm);
  int solved = 0;
  const int n = 30;
  for (int i = 0; i < n; ++i) {
    const double h = uniform(rng, 0.6, 1.1), rad = 0.9 * std::sqrt(uniform01(rng));
    const double th = uniform(rng, -pi, pi), yaw = uniform(rng, -pi, pi);
    Isometry3 T = Isometry3::Identity();
    T.linear() = Eigen::AngleAxisd(yaw, Vector3::UnitZ()).toRotationMatrix() * planar_T_palm.linear();
    T.translation() = Vector3(rad * std::cos(th), rad * std::sin(th), h);
    ik::StanceConstraints c = r.free_feet();
    c.hand = ik::HandConstraint{r.r_palm, T};
    const auto q = ik::find_grasping_configuration(r.model, r.limbs, c, r.pelvis, seeds(), "r_palm", rng, d);
    if (!q) continue;
    ++solved;
    const auto rep = ik::check_stance_constraints(r.model, kd, c, *q);
    INFO(rep.describe());
    CHECK(rep.ok());
  }
  CHECK(solved >= n * 9 / 10);
}

TEST_CASE("Alg. 2: out-of-reach grasps return nothing", "[ik][alg2]") {
  const DrcHubo& r = robot();
  ik::WholeBodyIkData<kin::Model> d(r.model);
  Rng rng(5);
  Isometry3 T = r.frame_at(r.stance, r.r_palm);
  SECTION("under the floor") { T.translation().z() = -0.2; }
  SECTION("2 m up") { T.translation().z() = 2.9; }
  ik::StanceConstraints c = r.free_feet();
  c.hand = ik::HandConstraint{r.r_palm, T};
  CHECK_FALSE(ik::find_grasping_configuration(r.model, r.limbs, c, r.pelvis, seeds(), "r_palm", rng, d));
}

TEST_CASE("Seed store: save, load, add, replace", "[ik][seeds]") {
  const auto path = std::filesystem::temp_directory_path() / "htamp_test_seeds.json";
  ik::SeedStore s = seeds();
  VectorX q = robot().stance;
  s.add({"mine", "l_palm", q});
  io::save_seeds(s, path.string());
  const ik::SeedStore back = io::load_seeds(path.string(), robot().model.nq());
  REQUIRE(back.size() == s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    CHECK(back.seeds()[i].name == s.seeds()[i].name);
    CHECK(back.seeds()[i].hand_frame == s.seeds()[i].hand_frame);
    CHECK(back.seeds()[i].q == s.seeds()[i].q);  // exact: 17 digits
  }
  q[0] = 1.0;
  s.add({"mine", "l_palm", q});
  CHECK(s.size() == back.size());
  CHECK(s.find("mine")->q[0] == 1.0);
  CHECK(s.remove("mine"));
  CHECK_FALSE(s.find("mine"));
  std::filesystem::remove(path);
}

TEST_CASE("Seed store: corrupt files raise SeedFileError naming the file", "[ik][seeds]") {
  const std::filesystem::path dir = std::filesystem::path(HTAMP_TEST_DATA_DIR) / "bad" / "seeds";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"truncated.json", "not valid JSON"},     {"wrong_format.json", "format"},
      {"no_seeds.json", "seeds"},               {"q_not_number.json", "is not a number"},
      {"ragged_q.json", "entries, expected"},   {"duplicate_name.json", "duplicate name"},
      {"missing_name.json", "name"},            {"missing_hand.json", "hand_frame"}};
  for (const auto& [file, what] : cases) {
    INFO(file);
    const std::string path = (dir / file).string();
    REQUIRE(std::filesystem::exists(path));
    try {
      (void)io::load_seeds(path);
      FAIL("no error for " << file);
    } catch (const io::SeedFileError& e) {
      const std::string msg = e.what();
      CHECK(msg.find(path) != std::string::npos);
      CHECK(msg.find(what) != std::string::npos);
    }
  }
  CHECK_THROWS_AS(io::load_seeds((dir / "does_not_exist.json").string()), htamp::Error);
  // The right size for another model is an error too.
  CHECK_THROWS_AS(io::load_seeds((dir / "ragged_q.json").string(), 3), io::SeedFileError);
}

TEST_CASE("Seed store: a file that parses but does not fit the model is refused, seed and field named",
          "[ik][seeds]") {
  const std::filesystem::path dir = std::filesystem::path(HTAMP_TEST_DATA_DIR) / "bad" / "seeds";
  const kin::Model& m = robot().model;
  // The generated seeds fit, for either hand.
  CHECK_NOTHROW(io::check_seeds_against(seeds(), m, "generated", drchubo::left_palm_frame));
  CHECK_NOTHROW(io::check_seeds_against(seeds(), m, "generated", drchubo::right_palm_frame));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"wrong_size_for_model.json", "seed 0 ('short'): q has 3 entries, the model has nq = 37"},
      {"unknown_hand_frame.json", "hand_frame 'l_hand' is not a frame"},
      {"no_seed_for_hand.json", "no seed has hand_frame 'l_palm'"},
      {"zero_quaternion.json", "is not a configuration of the model"},
      {"beyond_joint_limit.json", "q[10] = 7.5 is outside the joint limits"},
      {"huge_number.json", "q[8] = 1e+308 is outside"}};
  for (const auto& [file, what] : cases) {
    INFO(file);
    const std::string path = (dir / file).string();
    const ik::SeedStore store = io::load_seeds(path);  // each parses: the model refuses it
    try {
      io::check_seeds_against(store, m, path, drchubo::left_palm_frame);
      FAIL("no error for " << file);
    } catch (const io::SeedFileError& e) {
      const std::string msg = e.what();
      CHECK(msg.find(path) != std::string::npos);
      CHECK(msg.find(what) != std::string::npos);
    }
  }
}
