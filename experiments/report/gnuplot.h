#pragma once
// Line and error-bar plots rendered by gnuplot (Debian's gnuplot-nox) to PNG and SVG.
// The data go inline into the script, which is kept next to the figures so anyone can
// re-render or restyle them.
#include <functional>
#include <string>
#include <vector>

namespace rdfl {

struct Series {
  std::string name;
  std::vector<double> x, y;
  std::vector<double> err;  // optional: error bars (same length as y)
  bool points_only = false;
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
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  bool log_x = false;
  std::string kind = "lines";            // "lines" or "histogram" (boxes, x = bin centres)
  std::vector<std::string> xtic_labels;  // if set, x = 0, 1, … is labelled with these
};

// Writes STEM.gp and renders STEM.png and STEM.svg. Throws InputError if gnuplot is
// missing (the message says which package to install) or fails.
void RenderPlot(const Plot& plot, const std::string& stem);

// The same for any figure: `script(terminal, output)` is the gnuplot text that draws it
// with the given terminal line into the given file; PNG and SVG are rendered from it.
using GnuplotScript = std::function<std::string(const std::string& terminal, const std::string& output)>;
void RenderScript(const GnuplotScript& script, const std::string& stem);
std::string GnuplotQuote(const std::string& text);  // a gnuplot string literal

}  // namespace rdfl
