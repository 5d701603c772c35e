#include "sim/rate_scheduler.h"

#include <gtest/gtest.h>

namespace lander::sim {
namespace {

TEST(RateScheduler, FiresExactlyAtTheRateOverASecond) {
  RateScheduler scheduler(500.0);
  const int imu = scheduler.Add(200.0);  // does not divide 500: 2- and 3-step gaps
  const int gps = scheduler.Add(10.0);
  int imu_count = 0, gps_count = 0;
  int64_t last_imu = -1;
  for (int64_t step = 0; step < 500 * 10; ++step) {
    if (scheduler.Due(imu, step)) {
      if (last_imu >= 0) {
        const int64_t gap = step - last_imu;
        EXPECT_TRUE(gap == 2 || gap == 3) << gap;
      }
      last_imu = step;
      ++imu_count;
    }
    if (scheduler.Due(gps, step)) {
      EXPECT_EQ(step % 50, 0);
      ++gps_count;
    }
  }
  EXPECT_EQ(imu_count, 2000);
  EXPECT_EQ(gps_count, 100);
}

}  // namespace
}  // namespace lander::sim
