#include <benchmark/benchmark.h>

#include <vector>

#include "app/fly/demo_pilot.h"
#include "sim/attitude_filter.h"
#include "sim/sensors/imu_model.h"
#include "sim/simulator.h"

namespace lander::sim {
namespace {

// physics + flight controller + sensor models, hovering over the flat world: steps per second
void BM_StepVehicle(benchmark::State& state) {
  SimOptions options;
  options.start.p_W = Eigen::Vector3d(0, 0, 3);
  Simulator sim(options, FlatWorld());
  msgs::AttitudeThrustSetpoint hover;
  hover.mode = msgs::AttitudeThrustSetpoint::Mode::kAttitude;
  hover.thrust = options.vehicle.mass * kGravity;
  sim.SetSetpoint(hover);
  for (auto _ : state) {
    benchmark::DoNotOptimize(sim.Step());
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
  state.counters["real_time_factor"] =
      benchmark::Counter(state.iterations() * sim.timestep(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_StepVehicle)->Name("Sim/StepVehicle");

// the autopilot's attitude filter: one imu sample (gyro integration, accelerometer and compass
// corrections, bias learning), at 500 Hz on a slowly turning vehicle; the budget is 2 us
void BM_AttitudeFilter(benchmark::State& state) {
  ImuOptions imu_options;
  imu_options.rate = 500.0;
  ImuModel imu(imu_options, 1, "autopilot.imu");
  // a few thousand samples measured beforehand: the filter alone is timed
  std::vector<msgs::ImuSample> samples;
  for (int k = 0; k < 4096; ++k) {
    samples.push_back(imu.Measure(k / 500.0, Eigen::Vector3d(0.1, -0.2, kGravity),
                                  Eigen::Vector3d(0.01, 0.02, 0.3)));
  }
  AttitudeFilter filter(AttitudeFilterOptions{});
  filter.Align(0.0, Eigen::Vector3d(0, 0, kGravity), Eigen::Vector3d::Zero(),
               Eigen::Vector3d(0.0, 21.0, -43.0));
  msgs::MagSample mag;
  mag.valid = true;
  mag.field_B = Eigen::Vector3d(0.0, 21.0, -43.0);
  filter.OnMag(mag);
  double t = 0.0;
  size_t i = 0;
  for (auto _ : state) {
    msgs::ImuSample s = samples[i++ & 4095];
    t += 1.0 / 500.0;
    s.t = t;
    filter.Update(s);
    benchmark::DoNotOptimize(filter.q_W_B());
  }
  state.counters["samples_per_s"] =
      benchmark::Counter(state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AttitudeFilter)->Name("Sim/AttitudeFilter");

}  // namespace
}  // namespace lander::sim
