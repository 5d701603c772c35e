#include "app/fly/fly_demo.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace lander::sim {
namespace {

fly::FlyOptions WindyFlight(uint64_t seed) {
  fly::FlyOptions options;
  options.seed = seed;
  options.duration = 12.0;
  options.waypoints_W = {Eigen::Vector3d(4, 2, 3)};
  options.wind_W = Eigen::Vector3d(3, 1, 0);  // gusts make the seed matter to the flight
  return options;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(FlyDemo, SameSeedGivesByteIdenticalTrajectoryAndAnotherSeedDiffers) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "fly_determinism";
  std::filesystem::remove_all(dir);
  fly::WriteFlyOutputs(fly::RunFly(WindyFlight(7)), dir / "a");
  fly::WriteFlyOutputs(fly::RunFly(WindyFlight(7)), dir / "b");
  fly::WriteFlyOutputs(fly::RunFly(WindyFlight(8)), dir / "c");
  const std::string a = ReadFile(dir / "a" / "trajectory.csv");
  EXPECT_EQ(a, ReadFile(dir / "b" / "trajectory.csv"));
  EXPECT_NE(a, ReadFile(dir / "c" / "trajectory.csv"));
  std::filesystem::remove_all(dir);
}

// without wind nothing random reached the loop while the autopilot flew on the true attitude;
// on its own imu (and its own noise) seeds 3 and 4 fly apart, as `lander fly --seed 3` / `4` do
TEST(FlyDemo, InCalmAirTheAutopilotsOwnImuMakesTheSeedMatter) {
  fly::FlyOptions options;
  options.duration = 8.0;
  options.seed = 3;
  const fly::FlyResult three = fly::RunFly(options);
  options.seed = 4;
  const fly::FlyResult four = fly::RunFly(options);
  EXPECT_NE(three.trajectory_csv, four.trajectory_csv);
  for (const fly::FlyResult* r : {&three, &four}) {
    const auto& error = r->summary["autopilot"]["attitude_error_deg"];
    ASSERT_TRUE(error["rms"].is_number()) << r->summary.dump(2);
    EXPECT_GT(error["rms"].get<double>(), 0.0);
    EXPECT_LE(error["max"].get<double>(), 2.0);
    EXPECT_GE(error["max"].get<double>(), error["rms"].get<double>());
  }
}

TEST(FlyDemo, TrajectoryHasTheDocumentedHeaderAndOneRowPerFiftiethOfASecond) {
  fly::FlyOptions options;
  options.duration = 2.0;
  const fly::FlyResult result = fly::RunFly(options);
  std::istringstream csv(result.trajectory_csv);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "t,x,y,z,qw,qx,qy,qz,vx,vy,vz");
  int rows = 0;
  double last_t = -1.0;
  while (std::getline(csv, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    if (rows > 0) {
      EXPECT_NEAR(t - last_t, 0.02, 1e-9) << line;
    }
    last_t = t;
    ++rows;
  }
  EXPECT_EQ(rows, 100);
}

TEST(FlyDemo, ReachesEveryWaypointAndReportsIt) {
  fly::FlyOptions options;
  options.duration = 20.0;
  options.waypoints_W = {Eigen::Vector3d(5, 0, 3), Eigen::Vector3d(5, 5, 4)};
  const fly::FlyResult result = fly::RunFly(options);
  ASSERT_TRUE(result.ok) << result.summary.dump(2);
  const auto& waypoints = result.summary["waypoints"];
  ASSERT_EQ(waypoints.size(), 3u);  // takeoff point + two
  for (const auto& w : waypoints) EXPECT_TRUE(w["reached_at_s"].is_number()) << w.dump();
  const auto& p = result.summary["final"]["p_W"];
  EXPECT_NEAR(p[0].get<double>(), 5.0, 0.1);
  EXPECT_NEAR(p[1].get<double>(), 5.0, 0.1);
  EXPECT_NEAR(p[2].get<double>(), 4.0, 0.1);
}

}  // namespace
}  // namespace lander::sim
