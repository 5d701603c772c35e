#include "worlds/pieces.h"

#include <cmath>

#include "worlds/random_draws.h"

namespace lander::worlds {

Eigen::Quaterniond PieceAttitude(RandomStream& rng) {
  constexpr double kDeg = M_PI / 180.0;
  const Eigen::Quaterniond yaw(
      Eigen::AngleAxisd(Between(rng, 0, 2 * M_PI), Eigen::Vector3d::UnitZ()));
  if (Chance(rng, 0.15)) {
    const Eigen::Vector3d axis =
        Eigen::Vector3d(rng.Gaussian(), rng.Gaussian(), rng.Gaussian()).normalized();
    return yaw * Eigen::Quaterniond(Eigen::AngleAxisd(Between(rng, 0, M_PI), axis));
  }
  const double tilt = std::min(40.0, std::abs(rng.Gaussian()) * 12.0) * kDeg,
               heading = Between(rng, 0, 2 * M_PI);
  return Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(heading), std::sin(heading), 0)) * yaw;
}

Planes ChippedBox(RandomStream& rng, const Eigen::Vector3d& half) {
  Planes planes = BoxPlanes(half);
  const int chips = IntBetween(rng, 3, 6);
  for (int k = 0; k < chips; ++k) {
    const Eigen::Vector3d n =
        Eigen::Vector3d(rng.Gaussian(), rng.Gaussian(), rng.Gaussian()).normalized();
    const double support = half.dot(n.cwiseAbs());  // the farthest corner along n
    planes.push_back((Eigen::Vector4d() << n, Between(rng, 0.62, 0.9) * support).finished());
  }
  return planes;
}

}  // namespace lander::worlds
