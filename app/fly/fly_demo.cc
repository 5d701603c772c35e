#include "app/fly/fly_demo.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "app/fly/demo_pilot.h"
#include "core/validation.h"
#include "sim/simulator.h"

namespace lander::fly {
namespace {

constexpr double kLogPeriod = 0.02;  // s between trajectory rows

nlohmann::json ToJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

void AppendRow(std::string& csv, const sim::VehicleTruth& truth) {
  const Eigen::Vector3d& p = truth.p_W;
  const Eigen::Quaterniond& q = truth.q_W_B;
  const Eigen::Vector3d& v = truth.v_W;
  char row[256];
  std::snprintf(row, sizeof(row), "%.2f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                truth.t, p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z(), v.x(), v.y(), v.z());
  csv += row;
}

void WriteAtomically(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path partial = path.string() + ".partial";
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(partial.string() + ": cannot write");
  }
  std::filesystem::rename(partial, path);
}

}  // namespace

std::string FlyOptions::Validate() const {
  if (!IsPositive(duration)) return FieldError("duration", duration, "must be > 0");
  if (!IsPositive(takeoff_altitude)) {
    return FieldError("takeoff_altitude", takeoff_altitude, "must be > 0");
  }
  for (size_t i = 0; i < waypoints_W.size(); ++i) {
    if (!waypoints_W[i].allFinite()) {
      return "goto[" + std::to_string(i) + "]: must be finite";
    }
  }
  if (!wind_W.allFinite()) return "wind: must be finite";
  return "";
}

FlyResult RunFly(const FlyOptions& options) {
  ValidOrThrow(options, "FlyOptions");
  const auto wall_start = std::chrono::steady_clock::now();

  sim::SimOptions sim_options;
  sim_options.seed = options.seed;
  sim_options.wind.steady_W = options.wind_W;
  sim::Simulator sim(sim_options, sim::FlatWorld());

  std::vector<Eigen::Vector3d> route = {sim.truth().p_W.cwiseProduct(Eigen::Vector3d(1, 1, 0)) +
                                        Eigen::Vector3d(0, 0, options.takeoff_altitude)};
  route.insert(route.end(), options.waypoints_W.begin(), options.waypoints_W.end());
  DemoPilot pilot(DemoPilotOptions{}, sim_options.vehicle.mass, route, sim_options.start.yaw);

  FlyResult result;
  result.trajectory_csv = "t,x,y,z,qw,qx,qy,qz,vx,vy,vz\n";
  sim::RateScheduler log_clock(sim_options.physics_rate);
  const int log_event = log_clock.Add(1.0 / kLogPeriod);
  double max_tilt = 0.0;
  double max_speed = 0.0;
  const int64_t steps = std::llround(options.duration * sim_options.physics_rate);
  for (int64_t k = 0; k < steps && sim.status() == sim::SimStatus::kOk; ++k) {
    const sim::StepEvents events = sim.Step();
    const sim::VehicleTruth& truth = sim.truth();
    if (events.setpoint_due) sim.SetSetpoint(pilot.Update(1.0 / sim_options.setpoint_rate, truth));
    if (log_clock.Due(log_event, k)) AppendRow(result.trajectory_csv, truth);
    const double tilt =
        std::acos(std::clamp((truth.q_W_B * Eigen::Vector3d::UnitZ()).z(), -1.0, 1.0));
    max_tilt = std::max(max_tilt, tilt);
    max_speed = std::max(max_speed, truth.v_W.norm());
  }

  const sim::ContactReport& contacts = sim.contacts();
  const bool diverged = sim.status() != sim::SimStatus::kOk;  // or contacts dropped
  result.ok = !diverged && !contacts.ever_crash_contact;

  nlohmann::json waypoints = nlohmann::json::array();
  for (size_t i = 0; i < route.size(); ++i) {
    const double reached = pilot.reached_at()[i];
    waypoints.push_back(
        {{"target_W", ToJson(route[i])},
         {"reached_at_s", std::isnan(reached) ? nlohmann::json() : nlohmann::json(reached)}});
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  const msgs::BatteryStatus battery = sim.battery();
  result.summary = {
      {"status", diverged                      ? "diverged"
                 : contacts.ever_crash_contact ? "crashed"
                                               : "ok"},
      {"seed", options.seed},
      {"duration_s", sim.time()},
      {"physics_rate_hz", sim_options.physics_rate},
      {"waypoints", waypoints},
      {"final", {{"p_W", ToJson(sim.truth().p_W)}, {"v_W", ToJson(sim.truth().v_W)}}},
      {"max_tilt_deg", max_tilt * 180.0 / M_PI},
      {"max_speed_mps", max_speed},
      // the autopilot flies on its own imu and attitude filter: how far that was from the truth
      {"autopilot",
       {{"attitude_error_deg",
         {{"rms", sim.autopilot_attitude_error().RmsDeg()},
          {"max", sim.autopilot_attitude_error().MaxDeg()}}}}},
      {"crash_contact", contacts.ever_crash_contact},
      {"first_crash_part", contacts.first_crash_part},
      {"battery", {{"state_of_charge", battery.state_of_charge}, {"voltage_v", battery.voltage}}},
      // wall-clock figures differ between runs; everything outside "timing" is deterministic
      {"timing", {{"wall_s", wall}, {"real_time_factor", sim.truth().t / wall}}},
  };
  return result;
}

void WriteFlyOutputs(const FlyResult& result, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  WriteAtomically(dir / "trajectory.csv", result.trajectory_csv);
  WriteAtomically(dir / "summary.json", result.summary.dump(2) + "\n");
}

}  // namespace lander::fly
