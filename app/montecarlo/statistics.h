#pragma once

#include <vector>

namespace lander::montecarlo {

// a two-sided confidence interval on a proportion
struct Interval {
  double lo = 0.0;
  double hi = 0.0;
};

// Wilson score interval for `successes` out of `n` trials at the given two-sided confidence
// (Wilson 1927; Newcombe 1998 method 3): centre (p + z^2/2n) / (1 + z^2/n), half-width
// z sqrt(p(1-p)/n + z^2/4n^2) / (1 + z^2/n). n = 0 gives the uninformative [0, 1]
Interval WilsonInterval(int successes, int n, double confidence = 0.95);

// McNemar's exact test on paired binary outcomes: b pairs where only the first variant succeeded,
// c where only the second did. under H0 (equal success rates) b ~ Binomial(b + c, 1/2); the
// two-sided p-value is min(1, 2 P(X <= min(b, c))). b = c = 0 gives 1
double McNemarExactP(int b, int c);

// sample quantile by linear interpolation between order statistics (Hyndman & Fan type 7, the
// default of R and numpy): h = (n - 1) q, x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]).
// sorts a copy; NaN for an empty sample
double Quantile(std::vector<double> values, double q);

// the statistics the summary reports for one metric
struct Distribution {
  int n = 0;          // values that entered (finite ones)
  double mean = 0.0;  // NaN when n = 0, likewise below
  double median = 0.0;
  double p5 = 0.0;
  double p95 = 0.0;
};
Distribution Describe(const std::vector<double>& values);  // ignores non-finite values

}  // namespace lander::montecarlo
