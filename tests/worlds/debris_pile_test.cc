// the debris_pile preset: large heaps of slabs, blocks and fine debris on which level patches a
// footprint wide are rare. prints the distribution over 50 world seeds of the share of each
// heap's ground truth that is safe for the vehicle's footprint (the grader's,
// sim::VehicleOptions::FootprintRadius), with the heaps' sizes and heights. the heap's footprint
// is its convex hull, whose rim holds street between the outermost pieces: the share that counts
// is the one raised at least 0.5 m above the street, where a landing counts as on the heap
// reproduce: ctest -R DebrisPile -V (label worlds)
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "sim/vehicle_options.h"
#include "worlds/generator.h"
#include "worlds/ground_truth.h"

namespace lander::worlds {
namespace {

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1) + 0.5)];
}

TEST(DebrisPile, LevelPatchesOnTheHeapsAreRare) {
  GroundTruthOptions options;
  options.safety.footprint_radius = sim::VehicleOptions{}.FootprintRadius();
  const WorldSpec preset = Preset("debris_pile");
  // where a landing counts as on the heap (success.min_height_above_ground's default)
  const double min_height_above_street = 0.5;
  std::vector<double> fractions, raised_fractions, diameters, heights;
  std::printf("  seed heap  across_m  high_m  safe_%%  safe_raised_%%\n");
  for (uint64_t seed = 0; seed < 50; ++seed) {
    WorldSpec spec = preset;
    spec.seed = seed;
    const World world = Generate(spec);
    int heaps = 0;
    for (const Structure& s : world.structures) {
      if (s.kind != StructureKind::kPile || s.name.rfind("heap", 0) != 0) continue;
      ++heaps;
      Eigen::AlignedBox2d box;
      for (const Eigen::Vector2d& p : s.footprint) box.extend(p);
      // the ground truth over the heap alone, a footprint beyond it so its rim is judged whole
      box.extend(box.min() - Eigen::Vector2d::Constant(1.0));
      box.extend(box.max() + Eigen::Vector2d::Constant(1.0));
      const GroundTruth truth = GroundTruth::FromWorld(world.mjcf, box, options);
      const double fraction = truth.SafeFractionIn(s.footprint);
      const double raised =
          truth.SafeFractionIn(s.footprint, s.ground_height + min_height_above_street);
      fractions.push_back(fraction);
      raised_fractions.push_back(raised);
      diameters.push_back(2.0 * s.radius);
      heights.push_back(s.top_height - s.ground_height);
      std::printf("  %4llu %4s  %8.1f  %6.2f  %6.2f  %6.2f\n",
                  static_cast<unsigned long long>(seed), s.name.c_str() + 4, 2.0 * s.radius,
                  s.top_height - s.ground_height, 100.0 * fraction, 100.0 * raised);
    }
    EXPECT_EQ(heaps, preset.piles()) << "seed " << seed;
  }
  ASSERT_FALSE(fractions.empty());
  // the distribution of `share` over the heaps, and how many of them lie in [2 %, 15 %]
  auto report = [&](const char* what, const std::vector<double>& share) {
    int inside = 0;
    for (double f : share) inside += f >= 0.02 && f <= 0.15;
    std::printf(
        "  %s over %zu heaps of 50 seeds: min %.1f%%, 10%% %.1f%%, 25%% %.1f%%, median %.1f%%, "
        "75%% %.1f%%, 90%% %.1f%%, max %.1f%%; %d of %zu in [2%%, 15%%]\n",
        what, share.size(), 100 * Quantile(share, 0), 100 * Quantile(share, 0.1),
        100 * Quantile(share, 0.25), 100 * Quantile(share, 0.5), 100 * Quantile(share, 0.75),
        100 * Quantile(share, 0.9), 100 * Quantile(share, 1.0), inside, share.size());
    return inside;
  };
  report("safe share of the hull (street on the rim included)", fractions);
  const int inside = report("safe share of the heap itself (0.5 m or more up)", raised_fractions);
  std::printf("  across: %.1f to %.1f m (median %.1f); high: %.1f to %.1f m (median %.1f)\n",
              Quantile(diameters, 0), Quantile(diameters, 1), Quantile(diameters, 0.5),
              Quantile(heights, 0), Quantile(heights, 1), Quantile(heights, 0.5));
  // the preset as specified: level patches on the heap rare, but there
  EXPECT_GE(Quantile(raised_fractions, 0.5), 0.02);
  EXPECT_LE(Quantile(raised_fractions, 0.5), 0.15);
  EXPECT_GE(inside, static_cast<int>(0.9 * raised_fractions.size()));
  // 10 to 25 m across, 2 to 6 m high
  EXPECT_GE(Quantile(diameters, 0), 10.0);
  EXPECT_LE(Quantile(diameters, 1), 25.0);
  EXPECT_GE(Quantile(heights, 0), 2.0);
  EXPECT_LE(Quantile(heights, 1), 6.0);
}

}  // namespace
}  // namespace lander::worlds
