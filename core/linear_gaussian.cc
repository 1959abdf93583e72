#include "core/linear_gaussian.h"

#include <Eigen/Eigenvalues>

#include "core/error.h"

namespace rdfl {
namespace {

void CheckShape(const Eigen::MatrixXd& M, Eigen::Index rows, Eigen::Index cols, const std::string& what,
                const char* field) {
  if (M.rows() != rows || M.cols() != cols)
    throw InputError(Cat(what, ": ", field, " is ", M.rows(), "x", M.cols(), ", expected ", rows, "x", cols));
  if (!M.allFinite()) throw InputError(Cat(what, ": ", field, " has a non-finite entry"));
}

void CheckSymmetricPsd(const Eigen::MatrixXd& M, const std::string& what, const char* field) {
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  if ((M - M.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
    throw InputError(Cat(what, ": ", field, " must be symmetric"));
  if (M.size() == 0) return;
  const double lowest =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly).eigenvalues()(0);
  if (lowest < -1e-12 * scale)
    throw InputError(
        Cat(what, ": ", field, " must be positive semi-definite (smallest eigenvalue ", lowest, ")"));
}

}  // namespace

void ValidateLinearGaussian(const LinearGaussian<double>& system, const std::string& what) {
  const Eigen::Index n = system.A.rows();
  if (n < 1) throw InputError(Cat(what, ": A must have at least one row"));
  CheckShape(system.A, n, n, what, "A");
  if (system.B.cols() < 1) throw InputError(Cat(what, ": B must have at least one column (control)"));
  CheckShape(system.B, n, system.B.cols(), what, "B");
  CheckShape(system.c, n, 1, what, "c");
  CheckShape(system.Sigma, n, n, what, "Sigma");
  CheckSymmetricPsd(system.Sigma, what, "Sigma");
}

void QuadraticReward::Validate(int n, int m, const std::string& what) const {
  CheckShape(H, n + m, n + m, what, "H");
  CheckShape(h, n + m, 1, what, "h");
  if (!std::isfinite(r0)) throw InputError(Cat(what, ": r0 is not finite"));
  if ((H - H.transpose()).cwiseAbs().maxCoeff() > 1e-12 * std::max(1.0, H.cwiseAbs().maxCoeff()))
    throw InputError(Cat(what, ": H must be symmetric"));
}

QuadraticReward CombineQuadraticRewards(const std::vector<QuadraticReward>& bases, const Preference& w) {
  if (bases.empty()) throw InputError("reward bases: none given");
  if (w.size() != static_cast<Eigen::Index>(bases.size()))
    throw InputError(Cat("preference: ", w.size(), " weights for ", bases.size(), " reward bases"));
  QuadraticReward out{Eigen::MatrixXd::Zero(bases[0].H.rows(), bases[0].H.cols()),
                      Eigen::VectorXd::Zero(bases[0].h.size()), 0.0};
  for (std::size_t k = 0; k < bases.size(); ++k) {
    out.H += w(static_cast<Eigen::Index>(k)) * bases[k].H;
    out.h += w(static_cast<Eigen::Index>(k)) * bases[k].h;
    out.r0 += w(static_cast<Eigen::Index>(k)) * bases[k].r0;
  }
  return out;
}

void InitialState::Validate(int n, const std::string& what) const {
  CheckShape(mean, n, 1, what, "initial mean");
  CheckShape(covariance, n, n, what, "initial covariance");
  CheckSymmetricPsd(covariance, what, "initial covariance");
}

}  // namespace rdfl
