// the plots of both pages: gnuplot draws a known figure into SVG, the same bytes every time, and
// a broken script is one clear error with gnuplot's own message
#include "app/page/gnuplot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

namespace lander::page {
namespace {

// the <path> elements of an SVG
size_t Paths(const std::string& svg) {
  size_t n = 0;
  for (size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) ++n;
  return n;
}

TEST(Gnuplot, DrawsEachFigureIntoItsOwnSvg) {
  ASSERT_TRUE(GnuplotAvailable()) << "install gnuplot-nox (tools/setup.sh)";
  const std::vector<double> t = {0, 1, 2, 3}, y = {0, 1, 4, 9};
  GnuplotFigure line{640, 320,
                     Datablock("square", {t, y}) +
                         "set title 'a square law'\nplot $square using 1:2 with lines title "
                         "'y = t^2'"};
  GnuplotFigure bars{400, 300,
                     "set title " + Quoted("it's bars") + "\nplot '-' with boxes\n1 2\ne"};
  const std::vector<std::string> svgs = RenderSvg({line, bars});
  ASSERT_EQ(svgs.size(), 2u);
  EXPECT_NE(svgs[0].find("viewBox=\"0 0 640 320\""), std::string::npos);
  EXPECT_NE(svgs[1].find("viewBox=\"0 0 400 300\""), std::string::npos);
  EXPECT_NE(svgs[0].find("a square law"), std::string::npos);
  // noenhanced: the ^ prints as written, the doubled quote as one
  EXPECT_NE(svgs[0].find("y = t^2"), std::string::npos);
  EXPECT_NE(svgs[1].find("it's bars"), std::string::npos);
  EXPECT_EQ(svgs[0].find("<script"), std::string::npos);
  EXPECT_GT(Paths(svgs[0]), 3u);
}

TEST(Gnuplot, TheSameFiguresGiveTheSameBytes) {
  const GnuplotFigure f{500, 300,
                        Datablock("d", {{0, 1, 2}, {2, NAN, 3}}) + "plot $d using 1:2 with lines"};
  EXPECT_EQ(RenderSvg({f}), RenderSvg({f}));
}

TEST(Gnuplot, APictureInputIsEmbeddedInTheSvg) {
  // a 2 x 2 PNG (gnuplot draws no smaller image), written by hand so this test needs no image
  // library
  static const unsigned char kPng[] = {
      0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
      0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x02, 0x00, 0x00, 0x00, 0xfd,
      0xd4, 0x9a, 0x73, 0x00, 0x00, 0x00, 0x12, 0x49, 0x44, 0x41, 0x54, 0x78, 0xda, 0x63, 0xf8,
      0xcf, 0x00, 0x04, 0xff, 0x41, 0xe8, 0xff, 0xff, 0xff, 0x00, 0x1f, 0xee, 0x05, 0xfb, 0x97,
      0xae, 0x1c, 0x51, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};
  const GnuplotInput picture{"p.png",
                             std::string(reinterpret_cast<const char*>(kPng), sizeof(kPng))};
  const GnuplotFigure f{400, 300,
                        "plot 'p.png' binary filetype=png origin=(0,0) dx=1 dy=1 with rgbimage"};
  const std::vector<std::string> svgs = RenderSvg({f}, {picture});
  EXPECT_NE(svgs[0].find("<image"), std::string::npos);
  EXPECT_NE(svgs[0].find("data:image/png;base64,"), std::string::npos);
}

TEST(Gnuplot, ABrokenScriptIsAnErrorWithGnuplotsMessage) {
  const GnuplotFigure f{400, 300, "plot $missing using 1:2 with lines"};
  try {
    RenderSvg({f});
    FAIL() << "no error";
  } catch (const GnuplotError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot exited"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
}

TEST(Gnuplot, DatablocksHoldExactNumbersAndNaNForGaps) {
  EXPECT_EQ(Datablock("b", {{0.1, 2}, {1e-20, NAN}}), "$b << EOD\n0.1 1e-20\n2 NaN\nEOD\n");
  EXPECT_EQ(Quoted("it's"), "'it''s'");
  EXPECT_NE(SeriesColour(0), SeriesColour(1));
  EXPECT_EQ(SeriesColour(8), SeriesColour(0));
}

}  // namespace
}  // namespace lander::page
