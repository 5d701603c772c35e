#include "autonomy/control/axis_model.h"

#include <cmath>
#include <numeric>

namespace lander::control {

AxisModel DiscretizeAxis(double time_constant, double step) {
  const double tau = time_constant;
  const double h = step;
  // closed form of the lag: a(t) = u + (a0 - u) e^{-t/tau}, integrated twice
  const double e = tau > 0.0 ? std::exp(-h / tau) : 0.0;
  const double lag_v = tau * (1.0 - e);  // integral of e^{-t/tau} over the step
  const double lag_p = tau * (h - lag_v);
  AxisModel m;
  m.A << 1.0, h, lag_p,  //
      0.0, 1.0, lag_v,   //
      0.0, 0.0, e;
  m.B << 0.5 * h * h - lag_p, h - lag_v, 1.0 - e;
  m.E << 0.5 * h * h, h, 0.0;
  return m;
}

AxisPrediction Condense(const AxisModel& model, const std::vector<int>& block_lengths) {
  const int steps = std::accumulate(block_lengths.begin(), block_lengths.end(), 0);
  const int blocks = static_cast<int>(block_lengths.size());
  AxisPrediction out;
  out.Phi.resize(3 * steps, 3);
  out.Gamma.setZero(3 * steps, blocks);
  out.Psi.resize(3 * steps);

  Eigen::Matrix3d phi = Eigen::Matrix3d::Identity();
  Eigen::MatrixXd gamma = Eigen::MatrixXd::Zero(3, blocks);
  Eigen::Vector3d psi = Eigen::Vector3d::Zero();
  int k = 0;
  for (int j = 0; j < blocks; ++j) {
    for (int i = 0; i < block_lengths[j]; ++i, ++k) {
      phi = model.A * phi;
      gamma = model.A * gamma;
      gamma.col(j) += model.B;
      psi = model.A * psi + model.E;
      out.Phi.middleRows<3>(3 * k) = phi;
      out.Gamma.middleRows<3>(3 * k) = gamma;
      out.Psi.segment<3>(3 * k) = psi;
    }
  }
  return out;
}

}  // namespace lander::control
