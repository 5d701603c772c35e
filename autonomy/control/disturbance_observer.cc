#include "autonomy/control/disturbance_observer.h"

#include <cmath>

#include "core/validation.h"

namespace lander::control {

std::string DisturbanceObserverOptions::Validate() const {
  if (!IsPositive(time_constant)) return FieldError("time_constant", time_constant, "must be > 0");
  if (!IsNonNegative(max_disturbance)) {
    return FieldError("max_disturbance", max_disturbance, "must be >= 0");
  }
  return "";
}

DisturbanceObserver::DisturbanceObserver(const DisturbanceObserverOptions& options,
                                         const Eigen::Vector3d& lag_time_constant)
    : options_(options), tau_(lag_time_constant) {}

void DisturbanceObserver::Reset() {
  initialised_ = false;
  disturbance_W_.setZero();
  achieved_W_.setZero();
}

Eigen::Vector3d DisturbanceObserver::Update(double dt, const Eigen::Vector3d& v_W,
                                            const Eigen::Vector3d& command_W) {
  if (!initialised_ || !(dt > 0.0) || !std::isfinite(dt)) {
    initialised_ = true;
    v_previous_W_ = v_W;
    return Eigen::Vector3d::Zero();
  }
  // the lag model over the cycle, in closed form (as in DiscretizeAxis)
  Eigen::Vector3d dv_model;
  for (int a = 0; a < 3; ++a) {
    const double e = tau_[a] > 0.0 ? std::exp(-dt / tau_[a]) : 0.0;
    const double u = command_W[a];
    dv_model[a] = u * dt + (achieved_W_[a] - u) * tau_[a] * (1.0 - e);
    achieved_W_[a] = u + (achieved_W_[a] - u) * e;
  }
  const Eigen::Vector3d unexplained = (v_W - v_previous_W_ - dv_model) / dt;
  const Eigen::Vector3d residual = unexplained - disturbance_W_;
  disturbance_W_ += dt / (options_.time_constant + dt) * residual;
  const double norm = disturbance_W_.norm();
  if (norm > options_.max_disturbance) disturbance_W_ *= options_.max_disturbance / norm;
  v_previous_W_ = v_W;
  return residual;
}

}  // namespace lander::control
