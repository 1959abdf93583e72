#pragma once
// Line, band, categorical and bar plots rendered by gnuplot (Debian's gnuplot-nox) to PNG
// and SVG. The data go inline into the script, which is kept next to the figures so anyone
// can re-render or restyle them. Every figure follows the same rules: legends below the
// data (never over it, never squeezing it), one style per method (method_style.h), a
// curve that coincides with an earlier one says so in the legend, a constant series gets
// a readable y range.
#include <functional>
#include <string>
#include <vector>

#include "experiments/report/method_style.h"

namespace rdfl {

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::vector<double> err;  // optional (same length as y): error bars, or a band's half-width
  bool points_only = false;
  LineStyle style{};  // method_style.h; the default colour lets gnuplot choose
  bool band = false;  // draw err as a shaded band y ± err around the line instead of error bars
};

// A shaded interval of x (a P(w) region), or a vertical line when x0 == x1 (w_train).
struct Region {
  double x0, x1;
  std::string label;
  std::string colour = "#888888";
};

struct Plot {
  Plot(std::string title_, std::string xlabel_, std::string ylabel_, std::vector<Series> series_ = {},
       bool log_x_ = false, std::string kind_ = "lines")
      : title(std::move(title_)),
        xlabel(std::move(xlabel_)),
        ylabel(std::move(ylabel_)),
        series(std::move(series_)),
        log_x(log_x_),
        kind(std::move(kind_)) {}
  std::string title, xlabel, ylabel;  // a title may hold "\n" for a second (caption) line
  std::vector<Series> series;
  bool log_x = false;
  // "lines"; "histogram": bars side by side per bin (x = bin centres); "categories": x =
  // 0, 1, … are categories (xtic_labels), each series' points and error bars side by side,
  // never joined by lines.
  std::string kind = "lines";
  std::vector<std::string> xtic_labels;  // if set, x = 0, 1, … is labelled with these
  std::vector<Region> regions;
  bool zero_line = false;  // a horizontal line at y = 0 (paired differences)
};

// Writes STEM.gp and renders STEM.png and STEM.svg. Throws InputError if gnuplot is
// missing (the message says which package to install) or fails.
void RenderPlot(const Plot& plot, const std::string& stem);
// Several plots stacked vertically in one figure under one title.
void RenderPanels(const std::vector<Plot>& panels, const std::string& title, const std::string& stem);

// The gnuplot commands that draw `plot` after the terminal and output are set (exposed
// for tests). `prefix` keeps data-block names of several panels apart.
std::string PlotCommands(const Plot& plot, const std::string& prefix = "d");

// The same for any figure: `script(terminal, output)` is the gnuplot text that draws it
// with the given terminal line into the given file; PNG and SVG are rendered from it.
using GnuplotScript = std::function<std::string(const std::string& terminal, const std::string& output)>;
void RenderScript(const GnuplotScript& script, const std::string& stem, int height = 600);
std::string GnuplotQuote(const std::string& text);  // a gnuplot string literal ("\n" a line break)

}  // namespace rdfl
