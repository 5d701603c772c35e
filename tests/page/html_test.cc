// the pages' HTML helpers: escaping, RFC 4648 base64 (its test vectors), data URIs
#include "app/page/html.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace lander::page {
namespace {

TEST(PageHtml, Base64MatchesTheRfcVectors) {
  // RFC 4648, section 10
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00", 2)), "/wA=");
}

TEST(PageHtml, EscapeLeavesNoMarkup) {
  EXPECT_EQ(Escape("<a href=\"x\">&</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&lt;/a&gt;");
  EXPECT_EQ(DataUri("image/png", "foo"), "data:image/png;base64,Zm9v");
  EXPECT_EQ(ImageMime("a/map.svg"), "image/svg+xml");
  EXPECT_EQ(ImageMime("x.png"), "image/png");
  EXPECT_THROW(ImageMime("x.gif"), std::invalid_argument);
}

}  // namespace
}  // namespace lander::page
