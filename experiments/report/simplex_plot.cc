#include "experiments/report/simplex_plot.h"

#include <cmath>
#include <sstream>

#include "core/error.h"
#include "experiments/report/gnuplot.h"

namespace rdfl {

Eigen::Vector2d SimplexPosition(const Eigen::VectorXd& w) {
  return {w[1] + 0.5 * w[2], 0.5 * std::sqrt(3.0) * w[2]};
}

std::string SimplexVertexLabel(const std::vector<std::string>& basis_names, int k) {
  const std::string weights = k == 0 ? "w = 1/0/0" : k == 1 ? "w = 0/1/0" : "w = 0/0/1";
  if (basis_names.size() != 3) return Cat(weights, " (basis ", k + 1, ")");
  return Cat(basis_names[k], "\n", weights, " (basis ", k + 1, ")");
}

void RenderSimplex(const SimplexFigure& f, const std::string& stem) {
  for (const auto& w : f.w)
    if (w.size() != 3)
      throw InputError(Cat("plot: a simplex figure needs K = 3 preferences (got ", w.size(), ")"));
  if (!f.basis_names.empty() && f.basis_names.size() != 3)
    throw InputError(Cat("plot: a simplex figure needs 3 basis names (got ", f.basis_names.size(), ")"));
  // Equal ranges would make gnuplot refuse the colour box: widen a constant one.
  const double pad = f.colour_max > f.colour_min ? 0.0 : std::max(1.0, std::abs(f.colour_min)) * 1e-3;
  // Marker size from the spacing of the lattice, so neighbouring preferences nearly touch.
  const double spacing =
      f.w.size() > 1 ? 1.0 / std::max(1.0, (std::sqrt(8.0 * f.w.size() + 1.0) - 3.0) / 2.0) : 1.0;
  const double size = std::clamp(18.0 * spacing, 1.0, 6.0);
  RenderScript(
      [&](const std::string& terminal, const std::string& output) {
        std::ostringstream gp;
        gp.precision(10);
        gp << terminal << " noenhanced\nset output " << GnuplotQuote(output) << "\n";
        gp << "set title " << GnuplotQuote(f.title) << "\n";
        gp << "set size ratio -1\nunset xtics\nunset ytics\nunset border\nunset key\n";
        gp << "set xrange [-0.12:1.12]\nset yrange [" << (f.basis_names.empty() ? "-0.1:0.95" : "-0.16:1.02")
           << "]\n";
        if (f.diverging)
          gp << "set palette defined (0 '#2166ac', 1 '#67a9cf', 2 '#f7f7f7', 3 '#ef8a62', 4 '#b2182b')\n";
        else
          gp << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n";
        gp << "set cbrange [" << f.colour_min - pad << ":" << f.colour_max + pad << "]\n";
        gp << "set cblabel " << GnuplotQuote(f.colour_label) << "\n";
        gp << "set object 1 polygon from 0,0 to 1,0 to 0.5," << 0.5 * std::sqrt(3.0)
           << " to 0,0 fillstyle empty border lc rgb 'black' lw 1.5\n";
        // Below the bottom vertices, flush with the triangle's outer edges (so a long name
        // stays clear of the colour box), and above the top one, clear of its marker.
        const bool named = !f.basis_names.empty();
        gp << "set label 1 " << GnuplotQuote(SimplexVertexLabel(f.basis_names, 0))
           << (named ? " at -0.1,-0.07 left\n" : " at 0,-0.05 center\n");
        gp << "set label 2 " << GnuplotQuote(SimplexVertexLabel(f.basis_names, 1))
           << (named ? " at 1.1,-0.07 right\n" : " at 1,-0.05 center\n");
        gp << "set label 3 " << GnuplotQuote(SimplexVertexLabel(f.basis_names, 2)) << " at 0.5,"
           << 0.5 * std::sqrt(3.0) + (named ? 0.09 : 0.04) << " center\n";
        gp << "$d << EOD\n";
        for (std::size_t i = 0; i < f.w.size(); ++i) {
          const Eigen::Vector2d p = SimplexPosition(f.w[i]);
          gp << p.x() << " " << p.y() << " " << f.J[i] << "\n";
        }
        gp << "EOD\nplot $d using 1:2:3 with points pt 7 ps " << size << " lc palette\n";
        return gp.str();
      },
      stem);
}

}  // namespace rdfl
