#include "app/montecarlo/batch_options.h"

#include <gtest/gtest.h>

#include "app/montecarlo/batch_plan.h"

namespace lander::montecarlo {
namespace {

TEST(BatchOptions, DefaultsAreValid) { EXPECT_EQ(BatchOptions{}.Validate(), ""); }

TEST(BatchOptions, NamesTheOffendingField) {
  BatchOptions o;
  o.runs = 0;
  EXPECT_EQ(o.Validate().rfind("runs = 0", 0), 0u) << o.Validate();
  o = BatchOptions{};
  o.jobs = -1;
  EXPECT_EQ(o.Validate().rfind("jobs = -1", 0), 0u) << o.Validate();
  o = BatchOptions{};
  o.timeout_s = 0;
  EXPECT_EQ(o.Validate().rfind("timeout_s = 0", 0), 0u) << o.Validate();
  o = BatchOptions{};
  o.sets = {"novalue"};
  EXPECT_NE(o.Validate().find("novalue"), std::string::npos);
  o = BatchOptions{};
  o.compare = VariantAxis{"a", {"1", "2"}};
  o.sweep = VariantAxis{"b", {"1", "2"}};
  EXPECT_NE(o.Validate().find("compare and sweep"), std::string::npos);
}

TEST(ParseShard, AcceptsKOfMAndRejectsTheRest) {
  std::string error;
  const std::optional<Shard> s = ParseShard("3/4", &error);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->index, 3);
  EXPECT_EQ(s->count, 4);
  for (const char* bad : {"0/4", "5/4", "1/0", "a/4", "2", "2/4/1", "-1/4", ""}) {
    error.clear();
    EXPECT_FALSE(ParseShard(bad, &error)) << bad;
    EXPECT_NE(error.find("--shard"), std::string::npos) << bad;
  }
}

TEST(ParseVariantAxis, SplitsValuesAndChecksThem) {
  std::string error;
  const std::optional<VariantAxis> a = ParseVariantAxis("detector.kind=paper,px4", false, &error);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->path, "detector.kind");
  EXPECT_EQ(a->values, (std::vector<std::string>{"paper", "px4"}));
  EXPECT_TRUE(ParseVariantAxis("wind.speed=0,2.5,-1e1", true, &error));
  EXPECT_FALSE(ParseVariantAxis("wind.speed=0,fast", true, &error));
  EXPECT_NE(error.find("'fast' is not a number"), std::string::npos) << error;
  EXPECT_FALSE(ParseVariantAxis("detector=paper", false, &error));  // one value compares nothing
  EXPECT_FALSE(ParseVariantAxis("detector=paper,paper", false, &error));
  EXPECT_FALSE(ParseVariantAxis("=a,b", false, &error));
  EXPECT_FALSE(ParseVariantAxis("detector=a,,b", false, &error));
}

TEST(PlanEpisodes, ShardsAreDisjointAndCoverTheBatch) {
  BatchOptions o;
  o.runs = 11;
  o.seed0 = 100;
  o.compare = VariantAxis{"d", {"x", "y"}};
  std::set<EpisodeKey> all;
  size_t total = 0;
  for (int k = 1; k <= 4; ++k) {
    o.shard = Shard{k, 4};
    const std::vector<EpisodeKey> keys = PlanEpisodes(MakeManifest(o));
    total += keys.size();
    for (const EpisodeKey& key : keys) {
      EXPECT_TRUE(key.seed >= 100 && key.seed < 111);
      EXPECT_EQ((key.seed - 100) % 4, static_cast<uint64_t>(k - 1));
      all.insert(key);
    }
  }
  EXPECT_EQ(total, 22u);
  EXPECT_EQ(all.size(), 22u);
}

TEST(MakeManifest, VariantsCarryTheBatchOverridesThenTheirValue) {
  BatchOptions o;
  o.sets = {"a=1"};
  o.sweep = VariantAxis{"wind", {"0", "2"}};
  const Manifest m = MakeManifest(o);
  ASSERT_EQ(m.variants.size(), 2u);
  EXPECT_EQ(m.variants[1].name, "wind=2");
  EXPECT_EQ(m.variants[1].sets, (std::vector<std::string>{"a=1", "wind=2"}));
  EXPECT_EQ(*m.variants[1].value, 2.0);
  std::string error;
  const std::optional<Manifest> back = Manifest::FromJson(m.ToJson(), &error);
  ASSERT_TRUE(back) << error;
  EXPECT_TRUE(back->SameBatch(m));
}

}  // namespace
}  // namespace lander::montecarlo
