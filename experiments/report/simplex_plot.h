#pragma once
// A ternary heat map of J over the test preferences of a K = 3 sweep: each preference
// w = (w1, w2, w3) is drawn at its barycentric position in the simplex triangle, coloured
// by the mean deployed return there. The colour range is given so that the figures of
// the methods of one group share it and can be compared side by side.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace rdfl {

struct SimplexFigure {
  std::string title;
  std::vector<Eigen::VectorXd> w;  // test preferences, 3 entries each
  std::vector<double> J;           // the value at each
  double colour_min = 0.0, colour_max = 1.0;
  std::string colour_label = "J(w), mean over seeds";
  // A difference (RDF − DF): blue below 0, white at 0, red above, over a range symmetric
  // about 0; otherwise a sequential palette (viridis).
  bool diverging = false;
  // The reward bases' names for the vertex labels (empty: "basis k"); 3 entries otherwise.
  std::vector<std::string> basis_names;
};

// The label of vertex k (0, 1, 2): its weight vector and the basis' name, if any.
std::string SimplexVertexLabel(const std::vector<std::string>& basis_names, int k);

// (x, y) of a preference in the triangle with vertices basis 1 at (0, 0), basis 2 at
// (1, 0), basis 3 at (1/2, √3/2).
Eigen::Vector2d SimplexPosition(const Eigen::VectorXd& w);

// STEM.gp, STEM.png, STEM.svg (gnuplot.h). Throws InputError unless every w has 3 entries.
void RenderSimplex(const SimplexFigure& figure, const std::string& stem);

}  // namespace rdfl
