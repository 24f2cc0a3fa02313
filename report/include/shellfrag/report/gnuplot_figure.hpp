#pragma once
// Every plot shellfrag draws is drawn by gnuplot (Debian's gnuplot-nox), through its SVG
// terminal: the caller writes what to plot in gnuplot's own language, this file supplies the
// data, the terminal and the output, and returns SVG ready to inline in an HTML page.
//
//   GnuplotFigure fig;
//   fig.title = "F(m), impact-small";
//   fig.data.push_back({"F", {m, F, dF}});            // becomes the data block $F: m F dF per line
//   fig.script = "set logscale xy\n"
//                "plot $F using 1:2:3 with yerrorbars title 'model'";
//   std::string svg = render_svg(fig);
//
// Data blocks are written with shortest round-trip decimals; a non-finite value is written as
// NaN, which gnuplot skips. Every id inside the SVG (gnuplot's point symbols, clip paths) gets a
// prefix unique to the figure, so that several figures in one page never share an id.
#include <filesystem>
#include <string>
#include <vector>

namespace shellfrag::report {

// One gnuplot data block, `$name`: columns side by side, all of one length.
struct DataBlock {
  std::string name;                          // letters, digits, '_'; first a letter
  std::vector<std::vector<double>> columns;  // columns[c][row]
};

struct GnuplotFigure {
  std::string title;   // the SVG's <title> (what a screen reader or a tooltip shows)
  std::string script;  // gnuplot commands after the terminal is set: labels, ranges, plot
  std::vector<DataBlock> data;
  int width_px = 720;
  int height_px = 480;
  std::string font = "sans,11";
};

// Runs gnuplot on the figure and returns the <svg> element (no XML prolog). Throws
// NumericalError with gnuplot's first error line when gnuplot fails or draws nothing, and
// InputError when gnuplot is not installed; std::invalid_argument for a malformed DataBlock (a
// bug in the caller).
std::string render_svg(const GnuplotFigure& figure);

// The same SVG as the text of a standalone .svg file (XML prolog included).
std::string svg_file_text(const GnuplotFigure& figure);

// True when a gnuplot executable is found on PATH.
bool gnuplot_available();

}  // namespace shellfrag::report
