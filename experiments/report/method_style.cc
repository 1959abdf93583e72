#include "experiments/report/method_style.h"

#include <cmath>
#include <cstdint>
#include <sstream>

namespace rdfl {

namespace {

// Okabe–Ito: vermillion, blue, black, bluish green for the paper's four methods; the
// remaining colours for other names.
const LineStyle kDf{"#D55E00", 1, 7, 0.8};
const LineStyle kMle{"#0072B2", 2, 5, 0.8};
const LineStyle kTrue{"#000000", 4, 9, 0.9};
const char* const kOtherColours[] = {"#E69F00", "#CC79A7", "#56B4E9", "#8C6D31", "#999999"};
const int kOtherPoints[] = {11, 13, 15, 3, 1};
// RDF: bluish green and darker / lighter greens by λ's decade; open markers so that a
// marker of DF or MLE under RDF's shows through.
const char* const kRdfColours[] = {"#009E73", "#00664A", "#2FBF8F", "#1B7F3B", "#6FBF4F", "#004D38"};
const int kRdfPoints[] = {6, 4, 8, 12, 10, 14};

// By λ's nearest decade: 1 → 0, λ = 0 → 1, 0.1 → 2, 10 → 3, 100 → 4, the rest → 5.
int RdfIndex(double lambda) {
  if (!(lambda > 0.0)) return 1;
  const long decade = std::lround(std::log10(lambda));
  switch (decade) {
    case 0:
      return 0;
    case -1:
      return 2;
    case 1:
      return 3;
    case 2:
      return 4;
    default:
      return 5;  // 0.01 and below, 1000 and above
  }
}

std::uint32_t Fnv1a(const std::string& text) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : text) h = (h ^ c) * 16777619u;
  return h;
}

}  // namespace

LineStyle MethodStyle(const std::string& method, double lambda) {
  if (method == "df") return kDf;
  if (method == "mle") return kMle;
  if (method == "true") return kTrue;
  if (method == "rdf") {
    const int i = RdfIndex(lambda);
    return {kRdfColours[i], i % 2 == 0 ? 5 : 3, kRdfPoints[i], 1.0};
  }
  const std::uint32_t h = Fnv1a(method) % 5;
  return {kOtherColours[h], 6 + static_cast<int>(h % 3), kOtherPoints[h], 0.9};
}

LineStyle QuantityStyle(int index) {
  static const LineStyle kQuantities[] = {
      {"#332288", 1, 7, 0.5}, {"#AA4499", 2, 5, 0.5}, {"#117733", 4, 9, 0.5}};
  return kQuantities[index % 3];
}

std::string GnuplotStyle(const LineStyle& s) {
  std::ostringstream out;
  if (!s.colour.empty()) out << "lc rgb '" << s.colour << "' ";
  out << "dt " << s.dash << " pt " << s.point << " ps " << s.point_size;
  return out.str();
}

}  // namespace rdfl
