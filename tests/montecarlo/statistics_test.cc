#include "app/montecarlo/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace lander::montecarlo {
namespace {

constexpr double kZ95 = 1.959963984540054;  // standard normal 97.5% quantile

// Newcombe (1998), "Two-sided confidence intervals for the single proportion", Table I,
// method 3 (Wilson score interval without continuity correction), to 4 decimals
TEST(WilsonInterval, MatchesNewcombeTable) {
  struct Case {
    int k, n;
    double lo, hi;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0000, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const Interval ci = WilsonInterval(c.k, c.n);
    EXPECT_NEAR(ci.lo, c.lo, 5e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(ci.hi, c.hi, 5e-5) << c.k << "/" << c.n;
  }
}

TEST(WilsonInterval, ClosedFormsAtTheEnds) {
  // 0/n: [0, z^2/(n + z^2)]; n/n: [n/(n + z^2), 1]
  for (int n : {1, 10, 400}) {
    const Interval none = WilsonInterval(0, n), all = WilsonInterval(n, n);
    EXPECT_EQ(none.lo, 0.0);
    EXPECT_NEAR(none.hi, kZ95 * kZ95 / (n + kZ95 * kZ95), 1e-12);
    EXPECT_NEAR(all.lo, n / (n + kZ95 * kZ95), 1e-12);
    EXPECT_EQ(all.hi, 1.0);
  }
}

TEST(WilsonInterval, SymmetricInSuccessesAndFailuresAndShrinksWithN) {
  const Interval a = WilsonInterval(30, 100), b = WilsonInterval(70, 100);
  EXPECT_NEAR(a.lo, 1.0 - b.hi, 1e-12);
  EXPECT_NEAR(a.hi, 1.0 - b.lo, 1e-12);
  const Interval wide = WilsonInterval(9, 10), narrow = WilsonInterval(900, 1000);
  EXPECT_LT(narrow.hi - narrow.lo, wide.hi - wide.lo);
  EXPECT_TRUE(narrow.lo < 0.9 && 0.9 < narrow.hi);
  // no trials: nothing is known
  EXPECT_EQ(WilsonInterval(0, 0).lo, 0.0);
  EXPECT_EQ(WilsonInterval(0, 0).hi, 1.0);
  // a wider confidence gives a wider interval
  EXPECT_LT(WilsonInterval(30, 100, 0.99).lo, a.lo);
}

TEST(McNemarExact, BinomialTailsByHand) {
  // p = 2 sum_{i <= min(b,c)} C(b+c, i) / 2^(b+c)
  EXPECT_DOUBLE_EQ(McNemarExactP(2, 8), 2.0 * (1 + 10 + 45) / 1024.0);  // 0.109375
  EXPECT_DOUBLE_EQ(McNemarExactP(8, 2), McNemarExactP(2, 8));
  EXPECT_DOUBLE_EQ(McNemarExactP(0, 5), 2.0 / 32.0);
  EXPECT_DOUBLE_EQ(McNemarExactP(0, 1), 1.0);  // 2 * 1/2, capped at 1
  EXPECT_DOUBLE_EQ(McNemarExactP(4, 4), 1.0);
  EXPECT_DOUBLE_EQ(McNemarExactP(0, 0), 1.0);
}

// Fagerland, Lydersen & Laake (2013), "The McNemar test for binary matched-pairs data: mid-p and
// asymptotic are better than exact conditional", BMC Med Res Methodol 13:91: 1 and 7 discordant
// pairs give the exact conditional p = 0.070 (= 18/256)
TEST(McNemarExact, MatchesFagerlandExample) { EXPECT_NEAR(McNemarExactP(1, 7), 0.0703125, 1e-12); }

TEST(Quantile, LinearInterpolationOfOrderStatistics) {
  // the numpy / R type 7 definition
  EXPECT_DOUBLE_EQ(Quantile({5, 1, 4, 2, 3}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 0.05), 1.15);
  EXPECT_DOUBLE_EQ(Quantile({1, 2, 3, 4}, 0.95), 3.85);
  EXPECT_DOUBLE_EQ(Quantile({7}, 0.05), 7.0);
  EXPECT_TRUE(std::isnan(Quantile({}, 0.5)));
}

TEST(Describe, IgnoresMissingValues) {
  const Distribution d = Describe({1.0, NAN, 3.0, INFINITY, 2.0});
  EXPECT_EQ(d.n, 3);
  EXPECT_DOUBLE_EQ(d.mean, 2.0);
  EXPECT_DOUBLE_EQ(d.median, 2.0);
  EXPECT_DOUBLE_EQ(d.p5, 1.1);
  EXPECT_DOUBLE_EQ(d.p95, 2.9);
  EXPECT_EQ(Describe({}).n, 0);
  EXPECT_TRUE(std::isnan(Describe({NAN}).median));
}

}  // namespace
}  // namespace lander::montecarlo
