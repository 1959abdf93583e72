#include "experiments/report/gnuplot.h"

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "experiments/json_io.h"

namespace rdfl {

namespace {

std::string Quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) out += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  return out + "\"";
}

std::string Script(const Plot& plot, const std::string& terminal, const std::string& output) {
  std::ostringstream gp;
  gp.precision(10);
  gp << terminal << " noenhanced\nset output " << Quote(output) << "\n";
  gp << "set title " << Quote(plot.title) << "\nset xlabel " << Quote(plot.xlabel) << "\nset ylabel "
     << Quote(plot.ylabel) << "\n";
  gp << "set grid\nset key outside right top box\n";
  if (plot.log_x) gp << "set logscale x\n";
  if (!plot.xtic_labels.empty()) {
    gp << "set xtics (";
    for (std::size_t i = 0; i < plot.xtic_labels.size(); ++i)
      gp << (i ? ", " : "") << Quote(plot.xtic_labels[i]) << " " << i;
    gp << ") rotate by -20\nset xrange [-0.5:" << plot.xtic_labels.size() - 0.5 << "]\n";
  }
  if (plot.kind == "histogram") gp << "set style fill solid 0.4 border\nset boxwidth 0.9 relative\n";
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    gp << "$d" << i << " << EOD\n";
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      gp << s.x[k] << " " << s.y[k];
      if (!s.err.empty()) gp << " " << s.err[k];
      gp << "\n";
    }
    gp << "EOD\n";
  }
  gp << "plot ";
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const Series& s = plot.series[i];
    gp << (i ? ", " : "") << "$d" << i;
    if (plot.kind == "histogram")
      gp << " using 1:2 with boxes";
    else if (!s.err.empty() && s.points_only)
      gp << " using 1:2:3 with yerrorbars pt 7 ps 1.2";  // categories
    else if (!s.err.empty())
      gp << " using 1:2:3 with yerrorlines";
    else
      gp << " using 1:2 with " << (s.points_only ? "points pt 7 ps 1.2" : "linespoints pt 7 ps 0.6");
    gp << " lw 2 title " << Quote(s.name);
  }
  gp << "\n";
  return gp.str();
}

}  // namespace

std::string GnuplotQuote(const std::string& text) { return Quote(text); }

void RenderPlot(const Plot& plot, const std::string& stem) {
  RenderScript(
      [&](const std::string& terminal, const std::string& output) { return Script(plot, terminal, output); },
      stem);
}

void RenderScript(const GnuplotScript& figure, const std::string& stem) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0)
    throw InputError("plot: gnuplot is not installed (apt-get install gnuplot-nox, or run ./setup.sh)");
  const std::string script = figure("set terminal pngcairo size 960,600 font 'Sans,11'", stem + ".png") +
                             figure("set terminal svg size 960,600 font 'Sans,11'", stem + ".svg");
  WriteFileAtomic(stem + ".gp", script);
  const std::string cmd = "gnuplot " + Quote(stem + ".gp") + " 2> " + Quote(stem + ".gnuplot.log");
  if (std::system(cmd.c_str()) != 0)
    throw InputError(Cat("plot: gnuplot failed on '", stem, ".gp' (see ", stem, ".gnuplot.log)"));
  std::remove((stem + ".gnuplot.log").c_str());
}

}  // namespace rdfl
