// what an episode seed varies (scenario.randomize): each quantity from its own named stream of
// the episode seed, so the draws of one never depend on which others are enabled
#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/scenario/scenario.h"
#include "core/random_stream.h"

namespace lander::scenario {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// uniform in [-half_width, half_width]
double Symmetric(RandomStream& stream, double half_width) {
  return (2.0 * stream.Uniform() - 1.0) * half_width;
}

double Between(RandomStream& stream, const UniformRange& range) {
  return range.min + stream.Uniform() * (range.max - range.min);
}

// a window moved by dt, kept at t >= 0 with its length
void Shift(TimeWindow& w, double dt) {
  const double length = w.end - w.start;
  w.start = std::max(0.0, w.start + dt);
  w.end = w.start + length;
}

}  // namespace

void ApplyRandomize(Scenario& s, uint64_t seed) {
  const Randomize& r = s.randomize;
  s.seed = seed;
  if (r.sensor_noise) s.sim.seed = seed;
  if (r.world_seed) {
    RandomStream stream(seed, "randomize.world_seed");
    // 53 random bits: a uniform double holds no more
    s.world.spec.seed = static_cast<uint64_t>(stream.Uniform() * 9007199254740992.0);
  }
  if (r.start_position > 0.0) {
    RandomStream stream(seed, "randomize.start_position");
    s.sim.start.p_W.x() += Symmetric(stream, r.start_position);
    s.sim.start.p_W.y() += Symmetric(stream, r.start_position);
  }
  if (r.start_yaw_deg > 0.0) {
    RandomStream stream(seed, "randomize.start_yaw_deg");
    const double dyaw = Symmetric(stream, r.start_yaw_deg) * kDegToRad;
    s.sim.start.yaw += dyaw;  // the vehicle finds it out with its compass
  }
  if (r.mag_heading_error_deg > 0.0) {
    RandomStream stream(seed, "randomize.mag_heading_error_deg");
    s.sim.mag.heading_error_deg += Symmetric(stream, r.mag_heading_error_deg);
  }
  if (r.wind_speed.enabled || r.wind_direction_deg.enabled) {
    Eigen::Vector3d& wind = s.sim.wind.steady_W;
    double speed = wind.head<2>().norm();
    double direction = speed > 0.0 ? std::atan2(wind.y(), wind.x()) : 0.0;
    if (r.wind_speed.enabled) {
      RandomStream stream(seed, "randomize.wind_speed");
      speed = Between(stream, r.wind_speed);
    }
    if (r.wind_direction_deg.enabled) {
      RandomStream stream(seed, "randomize.wind_direction_deg");
      direction = Between(stream, r.wind_direction_deg) * kDegToRad;
    }
    wind.x() = speed * std::cos(direction);
    wind.y() = speed * std::sin(direction);
  }
  if (r.initial_charge.enabled) {
    RandomStream stream(seed, "randomize.initial_charge");
    s.sim.battery.initial_state_of_charge = Between(stream, r.initial_charge);
  }
  if (r.fault_time > 0.0) {
    RandomStream stream(seed, "randomize.fault_time");
    for (TimeWindow& w : s.sim.gps.dropouts) Shift(w, Symmetric(stream, r.fault_time));
    for (TimeWindow& w : s.sim.link.losses) Shift(w, Symmetric(stream, r.fault_time));
    // after the others, so a compass dropout leaves their draws as they were
    for (TimeWindow& w : s.sim.mag.dropouts) Shift(w, Symmetric(stream, r.fault_time));
  }
  if (r.trigger_time > 0.0 && s.planned) {
    RandomStream stream(seed, "randomize.trigger_time");
    s.planned->time_s = std::max(0.0, s.planned->time_s + Symmetric(stream, r.trigger_time));
  }
}

}  // namespace lander::scenario
