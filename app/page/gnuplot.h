#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace lander::page {

// one plot: gnuplot commands drawn into an SVG of width x height px under the common style
// (set ..., plot ...; the terminal and output lines are added)
struct GnuplotFigure {
  int width = 900;   // px
  int height = 380;  // px
  std::string commands;
};

// a file the commands read by name from gnuplot's working directory (a PNG for rgbimage)
struct GnuplotInput {
  std::string name;
  std::string bytes;
};

// gnuplot is missing or refused a script; the message says which and what it printed
class GnuplotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// runs gnuplot (Debian's gnuplot-nox) once for all figures, in a private temporary directory,
// and returns the SVG text of each in order. the same figures give the same bytes. throws
// GnuplotError
std::vector<std::string> RenderSvg(const std::vector<GnuplotFigure>& figures,
                                   const std::vector<GnuplotInput>& inputs = {});

// true when a `gnuplot` executable is on PATH (RenderSvg would find one)
bool GnuplotAvailable();

// the commands every figure starts with: fonts, grid, key and the series colours, so both pages
// look alike
std::string CommonStyle();

// a gnuplot string literal: 'text' with quotes doubled (the terminal is noenhanced, so _ and ^
// print as written)
std::string Quoted(const std::string& text);

// an inline data block `$name << EOD`: row i holds columns[k][i] for every k, numbers in their
// shortest exact form, NaN (missing: a gap in a line) as NaN
std::string Datablock(const std::string& name, const std::vector<std::vector<double>>& columns);

// the colour of series i ('#rrggbb'), the palette of linetypes 1..8 in CommonStyle()
std::string SeriesColour(int i);

}  // namespace lander::page
