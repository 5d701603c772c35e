#pragma once

#include <boost/math/distributions/chi_squared.hpp>

namespace lander::estimation {

// the p-quantile of the chi-square distribution with k degrees of freedom: the Mahalanobis
// gate of a k-dimensional measurement that a consistent filter passes with probability p
inline double ChiSquareQuantile(double p, int k) {
  return boost::math::quantile(boost::math::chi_squared_distribution<double>(k), p);
}

}  // namespace lander::estimation
