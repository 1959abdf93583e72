#include "experiments/report/gnuplot.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "experiments/io/json_io.h"

namespace rdfl {

namespace {

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '\n')
      out += "\\n";
    else
      out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  }
  return out + "\"";
}

// The y range the data need (values and error bars or bands): [lo, hi], empty if none.
std::pair<double, double> YExtent(const Plot& plot) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : plot.series)
    for (std::size_t k = 0; k < s.y.size(); ++k) {
      const double e = k < s.err.size() ? std::abs(s.err[k]) : 0.0;
      if (!std::isfinite(s.y[k])) continue;
      lo = std::min(lo, s.y[k] - e);
      hi = std::max(hi, s.y[k] + e);
    }
  return {lo, hi};
}

// The index of an earlier line series that `j` matches to plotting precision (a thousandth
// of the figure's y range), or -1: the legend then says so, since one curve hides the other.
int IdenticalTo(const Plot& plot, std::size_t j, double y_range) {
  const Series& b = plot.series[j];
  const double tol = 1e-3 * (y_range > 0.0 ? y_range : std::max(1.0, std::abs(b.y.empty() ? 0.0 : b.y[0])));
  for (std::size_t i = 0; i < j; ++i) {
    const Series& a = plot.series[i];
    if (a.x.size() != b.x.size() || a.x.empty()) continue;
    bool same = true;
    for (std::size_t k = 0; k < a.x.size() && same; ++k)
      same = std::abs(a.x[k] - b.x[k]) <= 1e-12 * std::max(1.0, std::abs(a.x[k])) &&
             std::abs(a.y[k] - b.y[k]) <= tol;
    if (same) return static_cast<int>(i);
  }
  return -1;
}

// The width of one bar of a histogram: the bins' spacing shared by its series.
double BarWidth(const Plot& plot) {
  double spacing = 1.0;
  const auto& x = plot.series.front().x;
  if (x.size() > 1) {
    spacing = x[1] - x[0];
    for (std::size_t k = 2; k < x.size(); ++k) spacing = std::min(spacing, x[k] - x[k - 1]);
  }
  return 0.8 * spacing / static_cast<double>(plot.series.size());
}

// Bars of series i of n side by side around their bin centre, so that no series hides
// another's bar.
double BarOffset(const Plot& plot, std::size_t i, std::size_t n) {
  return (static_cast<double>(i) - 0.5 * static_cast<double>(n - 1)) * BarWidth(plot);
}

// Category points of the series that share a category side by side, so that no error bar
// hides another; a series alone in its category stays at the category's centre.
double CategoryOffset(const Plot& plot, std::size_t i, double x) {
  std::size_t rank = 0, sharing = 0;
  for (std::size_t j = 0; j < plot.series.size(); ++j) {
    const auto& xs = plot.series[j].x;
    if (std::find(xs.begin(), xs.end(), x) == xs.end()) continue;
    if (j < i) ++rank;
    ++sharing;
  }
  if (sharing < 2) return 0.0;
  const double step = std::min(0.6 / static_cast<double>(sharing), 0.15);
  return (static_cast<double>(rank) - 0.5 * static_cast<double>(sharing - 1)) * step;
}

}  // namespace

std::string GnuplotQuote(const std::string& text) { return Quote(text); }

std::string PlotCommands(const Plot& plot, const std::string& prefix) {
  std::ostringstream gp;
  gp.precision(10);
  // `reset` clears the settings of a previous figure of the same script (the PNG before
  // the SVG, the panel above) but not the terminal or the output.
  gp << "reset\nset title " << Quote(plot.title) << "\nset xlabel " << Quote(plot.xlabel) << "\nset ylabel "
     << Quote(plot.ylabel) << "\n";
  gp << "set grid\nset key outside below center horizontal Left reverse box height 0.6\n";
  // gnuplot does not make room for a key below the x label: the bottom margin is set from
  // an estimate of the key's rows (names of the longest length side by side in ~90 columns).
  std::size_t longest = 0, titled = 0;
  for (const auto& s : plot.series) longest = std::max(longest, s.name.size() + 18), ++titled;
  const std::size_t columns =
      std::clamp<std::size_t>(90 / std::max<std::size_t>(longest, 1), 1, std::max<std::size_t>(titled, 1));
  const std::size_t rows = (titled + columns - 1) / columns;
  const bool rotated = plot.xtic_labels.size() > 3;
  gp << "set bmargin " << 4.5 + 1.3 * static_cast<double>(rows) + (rotated ? 2.0 : 0.0) << "\n";
  if (plot.log_x) gp << "set logscale x\n";
  if (!plot.xtic_labels.empty()) {
    gp << "set xtics (";
    for (std::size_t i = 0; i < plot.xtic_labels.size(); ++i)
      gp << (i ? ", " : "") << Quote(plot.xtic_labels[i]) << " " << i;
    gp << ")" << (plot.xtic_labels.size() > 3 ? " rotate by -15" : "")
       << "\nset xrange [-0.5:" << plot.xtic_labels.size() - 0.5 << "]\n";
  }
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  for (const auto& s : plot.series)
    for (double x : s.x) x_lo = std::min(x_lo, x), x_hi = std::max(x_hi, x);
  for (std::size_t k = 0; k < plot.regions.size(); ++k) {
    const Region& r = plot.regions[k];
    const int tag = static_cast<int>(k) + 1;
    const double label_y = 0.95 - 0.06 * static_cast<double>(k);
    if (r.x0 == r.x1)
      gp << "set arrow " << tag << " from " << r.x0 << ", graph 0 to " << r.x0
         << ", graph 1 nohead dt 2 lw 1.5 lc rgb '" << r.colour << "' front\n";
    else
      gp << "set object " << tag << " rect from " << r.x0 << ", graph 0 to " << r.x1
         << ", graph 1 behind fc rgb '" << r.colour << "' fs transparent solid 0.12 noborder\n";
    // A label in the right half of the data runs leftwards, so that it is not clipped.
    const bool right = r.x0 > 0.5 * (x_lo + x_hi) && r.x0 == r.x1;
    gp << "set label " << tag << " " << Quote(r.label) << " at " << r.x0 << ", graph " << label_y
       << (right ? " right offset -0.5,0" : " left offset 0.5,0") << " tc rgb '" << r.colour << "' front\n";
  }
  const auto [lo, hi] = YExtent(plot);
  const double y_range = std::isfinite(lo) ? hi - lo : 0.0;
  if (std::isfinite(lo) && y_range <= 1e-9 * std::max({1.0, std::abs(lo), std::abs(hi)})) {
    // gnuplot would widen a constant range by ±1 %, which draws rounding as a slope.
    const double c = 0.5 * (lo + hi), pad = std::max(1.0, 0.1 * std::abs(c));
    gp << "set yrange [" << c - pad << ":" << c + pad << "]\n";
  } else if (plot.kind == "histogram") {
    gp << "set yrange [0:*]\n";
  }
  if (plot.zero_line)
    gp << "set arrow 99 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#444444' lw 1\n";
  const std::size_t n = plot.series.size();
  if (plot.kind == "histogram" && n > 0)
    gp << "set style fill solid 0.75 border lc rgb '#333333'\nset boxwidth " << BarWidth(plot)
       << " absolute\n";
  for (std::size_t i = 0; i < n; ++i) {
    const Series& s = plot.series[i];
    gp << "$" << prefix << i << " << EOD\n";
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      const double dx = plot.kind == "histogram"    ? BarOffset(plot, i, n)
                        : plot.kind == "categories" ? CategoryOffset(plot, i, s.x[k])
                                                    : 0.0;
      gp << s.x[k] + dx << " " << s.y[k];
      if (!s.err.empty()) gp << " " << s.err[k];
      gp << "\n";
    }
    gp << "EOD\n";
  }
  std::vector<std::string> clauses;
  for (std::size_t i = 0; i < n; ++i) {  // bands under every line
    const Series& s = plot.series[i];
    if (!s.band || s.err.empty() || plot.kind != "lines") continue;
    clauses.push_back(Cat("$", prefix, i, " using 1:($2-$3):($2+$3) with filledcurves",
                          s.style.colour.empty() ? "" : " fc rgb '" + s.style.colour + "'",
                          " fs transparent solid 0.18 noborder notitle"));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Series& s = plot.series[i];
    // Error bars are drawn solid: a dotted error bar is hard to read (colour and marker
    // still tell the methods apart).
    LineStyle solid = s.style;
    solid.dash = 1;
    const std::string style = GnuplotStyle(s.style), bars = GnuplotStyle(solid);
    std::string title = s.name;
    if (plot.kind == "lines") {
      const int same = IdenticalTo(plot, i, y_range);
      if (same >= 0) title += " (identical to " + plot.series[static_cast<std::size_t>(same)].name + ")";
    }
    std::string with;
    if (plot.kind == "histogram")
      with = " using 1:2 with boxes" +
             (s.style.colour.empty() ? std::string() : " fc rgb '" + s.style.colour + "'");
    else if (plot.kind == "categories" || s.points_only)
      with = s.err.empty() ? " using 1:2 with points " + style + " lw 2"
                           : " using 1:2:3 with yerrorbars " + bars + " lw 2";
    else if (!s.err.empty() && !s.band)
      with = " using 1:2:3 with yerrorlines " + bars + " lw 2";
    else
      with = " using 1:2 with linespoints " + style + " lw 2";
    clauses.push_back(Cat("$", prefix, i, with, " title ", Quote(title)));
  }
  gp << "plot ";
  for (std::size_t i = 0; i < clauses.size(); ++i) gp << (i ? ", \\\n     " : "") << clauses[i];
  gp << "\n";
  return gp.str();
}

void RenderPlot(const Plot& plot, const std::string& stem) {
  RenderScript(
      [&](const std::string& terminal, const std::string& output) {
        return terminal + " noenhanced\nset output " + Quote(output) + "\n" + PlotCommands(plot);
      },
      stem);
}

void RenderPanels(const std::vector<Plot>& panels, const std::string& title, const std::string& stem) {
  RenderScript(
      [&](const std::string& terminal, const std::string& output) {
        std::string gp = terminal + " noenhanced\nset output " + Quote(output) + "\nset multiplot layout " +
                         Cat(panels.size()) + ",1 title " + Quote(title) + "\n";
        for (std::size_t i = 0; i < panels.size(); ++i) gp += PlotCommands(panels[i], Cat("p", i, "d"));
        return gp + "unset multiplot\n";
      },
      stem, 120 + 440 * static_cast<int>(panels.size()));
}

void RenderScript(const GnuplotScript& figure, const std::string& stem, int height) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    throw InputError("plot: gnuplot is not installed (apt-get install gnuplot-nox, or run ./setup.sh)");
  const std::string size = Cat(" size 960,", height, " font 'Sans,11'");
  const std::string script = figure("set terminal pngcairo" + size, stem + ".png") +
                             figure("set terminal svg" + size, stem + ".svg");
  WriteFileAtomic(stem + ".gp", script);
  const std::string cmd = "gnuplot " + Quote(stem + ".gp") + " 2> " + Quote(stem + ".gnuplot.log");
  if (std::system(cmd.c_str()) != 0)
    throw InputError(Cat("plot: gnuplot failed on '", stem, ".gp' (see ", stem, ".gnuplot.log)"));
  std::remove((stem + ".gnuplot.log").c_str());
}

}  // namespace rdfl
