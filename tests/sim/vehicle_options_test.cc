#include "sim/vehicle_options.h"

#include <gtest/gtest.h>

#include "app/fly/demo_pilot.h"
#include "app/fly/fly_demo.h"
#include "sim/sim_options.h"

namespace lander::sim {
namespace {

TEST(VehicleOptions, DefaultsAreValid) {
  EXPECT_EQ(VehicleOptions{}.Validate(), "");
  EXPECT_EQ(FlightControllerOptions{}.Validate(), "");
  EXPECT_EQ(SimOptions{}.Validate(), "");
  EXPECT_EQ(fly::DemoPilotOptions{}.Validate(), "");
  EXPECT_EQ(fly::FlyOptions{}.Validate(), "");
}

TEST(VehicleOptions, NegativeMassIsRejectedByName) {
  VehicleOptions v;
  v.mass = -2.4;
  {
    const std::string error = v.Validate();
    EXPECT_NE(error.find("mass"), std::string::npos) << error;
  }
}

TEST(VehicleOptions, InvertedThrustLimitsAreRejectedByName) {
  VehicleOptions v;
  v.thrust_min = 10.0;
  v.thrust_max = 5.0;
  EXPECT_NE(v.Validate().find("thrust_max"), std::string::npos) << v.Validate();
}

TEST(VehicleOptions, ZeroMotorTimeConstantIsRejectedByName) {
  VehicleOptions v;
  v.motor_time_constant = 0.0;
  EXPECT_NE(v.Validate().find("motor_time_constant"), std::string::npos) << v.Validate();
}

TEST(VehicleOptions, NanIsRejected) {
  VehicleOptions v;
  v.arm_length = std::nan("");
  EXPECT_NE(v.Validate().find("arm_length"), std::string::npos) << v.Validate();
}

TEST(VehicleOptions, ThrustThatCannotLiftTheWeightIsRejected) {
  VehicleOptions v;
  v.thrust_max = 0.2 * v.mass * kGravity;  // 4 rotors give 0.8 of the weight
  EXPECT_NE(v.Validate().find("thrust_max"), std::string::npos) << v.Validate();
}

TEST(SimOptions, ErrorsCarryTheFieldPath) {
  SimOptions s;
  s.vehicle.mass = 0.0;
  EXPECT_EQ(s.Validate().rfind("vehicle.mass", 0), 0u) << s.Validate();
  s = SimOptions{};
  s.imu.rate = 1000.0;  // faster than physics
  EXPECT_NE(s.Validate().find("imu.rate"), std::string::npos) << s.Validate();
  s = SimOptions{};
  s.setpoint_rate = 200.0;  // the flight controller takes at most 100 Hz
  EXPECT_NE(s.Validate().find("setpoint_rate"), std::string::npos) << s.Validate();
}

}  // namespace
}  // namespace lander::sim
