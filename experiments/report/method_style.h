#pragma once
// One colour, dash pattern and marker per method, fixed by the method's name, so that DF
// (say) looks the same in every figure of a sweep and of docs/figures. Colours are the
// Okabe–Ito palette (distinguishable with the common colour-vision deficiencies); every
// method also has its own dash and marker, so two curves that coincide both stay visible.
#include <string>

namespace rdfl {

struct LineStyle {
  std::string colour;  // "#rrggbb"; empty: gnuplot's default sequence
  int dash = 1;        // gnuplot dashtype
  int point = 7;       // gnuplot pointtype
  double point_size = 0.8;
};

// The style of a method ("df", "mle", "true", "rdf", or any other name a domain or plugin
// adds). RDF cells of different λ share RDF's hue family and differ in shade and marker,
// chosen from λ's decade (λ = 0, 0.01, 0.1, 1, 10, 100, 1000 and beyond), so the same λ
// has the same style in every figure. Names outside the table get a style from a hash of
// the name: the same name always gets the same style.
LineStyle MethodStyle(const std::string& method, double lambda = 0.0);

// Styles for series that are quantities rather than methods (Fig 3: J(w_train), J(avg)),
// distinct from every method's colour.
LineStyle QuantityStyle(int index);

// "lc rgb '#…' dt D pt P ps S" for a gnuplot plot clause.
std::string GnuplotStyle(const LineStyle& style);

}  // namespace rdfl
