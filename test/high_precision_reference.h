#pragma once
// A reference for the DF gradient of the file domain's kernel mixture, computed in 50
// significant digits (boost::multiprecision::cpp_bin_float_50) by dense linear algebra,
// so that the error of the double-precision pipeline (experiments/objective.cc) can be
// measured, not estimated. Same mathematics as docs/math.md, written independently:
//   P_θ = Σ_j softmax(θ)_j K_j,  ∂P/∂θ_i = Σ_j s_j (δ_ij − s_i) K_j
//   V* by Newton (soft policy iteration) on V = τ LSE((R + γ P V)/τ), to 1e-40
//   dQ*/dθ_i = M⁻¹ B_i,  B_i = γ ∂P/∂θ_i V*,  M = I − γ P Π        (forward mode)
//   J = d0ᵀ V^π,  dJ/dθ_i = ρᵀ dΠ_i Q^π,  ρᵀ = d0ᵀ (I − γ Π P*)⁻¹
// The data (kernels, P*, R_w, d0, θ, γ, τ) are the double values rdfl sees; only the
// arithmetic is exact to ~1e-50, so the reference's own error is far below any double's.
#include <Eigen/Core>
#include <vector>

namespace rdfl::test {

struct DenseMdp {
  int n = 0, m = 0;
  std::vector<Eigen::MatrixXd> kernels;  // each (n·m) × n, rows of probabilities
  Eigen::MatrixXd P_true;                // (n·m) × n
  Eigen::VectorXd R;                     // (n·m), the combined reward R_w
  Eigen::VectorXd d0;                    // n
  double gamma = 0.9, tau = 1.0;
};

struct ReferenceGradient {
  double J = 0.0;
  Eigen::VectorXd gradient;  // dJ/dθ, rounded to double at the end
  int newton_iterations = 0;
};

// Throws std::runtime_error when Newton does not converge in 500 iterations.
ReferenceGradient HighPrecisionDfGradient(const DenseMdp& mdp, const Eigen::VectorXd& theta);

}  // namespace rdfl::test
