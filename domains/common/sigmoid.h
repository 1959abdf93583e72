#pragma once
// The logistic function for double and Jet: the slip probability of the grid domains'
// models (deep-sea-treasure, resource-gathering, fruit-tree), P(move as intended) = σ(θ_a).
#include <cmath>

namespace rdfl {

template <class T>
T Sigmoid(const T& x) {
  using std::exp;
  return T(1.0) / (T(1.0) + exp(-x));
}

}  // namespace rdfl
