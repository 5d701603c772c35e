#include "app/montecarlo/statistics.h"

#include <algorithm>
#include <boost/math/distributions/binomial.hpp>
#include <boost/math/distributions/normal.hpp>
#include <cmath>
#include <limits>

namespace lander::montecarlo {

Interval WilsonInterval(int successes, int n, double confidence) {
  if (n <= 0) return {0.0, 1.0};
  const double z =
      boost::math::quantile(boost::math::normal_distribution<double>(), 0.5 + confidence / 2.0);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double denominator = 1.0 + z2 / n;
  const double centre = (p + z2 / (2.0 * n)) / denominator;
  const double half = z * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n)) / denominator;
  // the exact ends for 0 and n successes, without rounding past them
  return {successes == 0 ? 0.0 : std::max(0.0, centre - half),
          successes == n ? 1.0 : std::min(1.0, centre + half)};
}

double McNemarExactP(int b, int c) {
  const int discordant = b + c;
  if (discordant == 0) return 1.0;
  const boost::math::binomial_distribution<double> binomial(discordant, 0.5);
  return std::min(1.0, 2.0 * boost::math::cdf(binomial, std::min(b, c)));
}

double Quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const double h = (values.size() - 1) * std::clamp(q, 0.0, 1.0);
  const size_t below = static_cast<size_t>(std::floor(h));
  const size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (h - below) * (values[above] - values[below]);
}

Distribution Describe(const std::vector<double>& values) {
  std::vector<double> finite;
  for (double v : values) {
    if (std::isfinite(v)) finite.push_back(v);
  }
  Distribution d;
  d.n = static_cast<int>(finite.size());
  if (finite.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    d.mean = d.median = d.p5 = d.p95 = nan;
    return d;
  }
  double sum = 0.0;
  for (double v : finite) sum += v;
  d.mean = sum / finite.size();
  d.median = Quantile(finite, 0.5);
  d.p5 = Quantile(finite, 0.05);
  d.p95 = Quantile(finite, 0.95);
  return d;
}

}  // namespace lander::montecarlo
