#include "solvers/lockstep_gmres.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace rdfl {

namespace {

using Vec = Eigen::VectorXd;

// Where a system is in its own GMRES run: the next lockstep step either extends its
// Arnoldi basis (kArnoldi) or ends its restart cycle with the update and the true
// residual (kUpdate). Both cost one preconditioner and one matrix application, so every
// step is one pass of each kernel over the whole block.
enum class Phase { kArnoldi, kUpdate, kDone };

struct Lane {
  Phase phase = Phase::kDone;
  Eigen::MatrixXd* V = nullptr;
  Eigen::MatrixXd H;
  Vec x, r, z, w, cs, sn, g, y, h;
  double b_norm = 0.0, target = 0.0, beta = 0.0;
  int j = 0;
  GmresResult result;
};

// Copies system b's n-vector into / out of an interleaved block of `count` systems.
void Put(const double* v, int n, int b, int count, double* block) {
  for (int i = 0; i < n; ++i) block[static_cast<std::size_t>(i) * count + b] = v[i];
}
void Take(const double* block, int n, int b, int count, double* v) {
  for (int i = 0; i < n; ++i) v[i] = block[static_cast<std::size_t>(i) * count + b];
}
// The same for the systems (lanes[k], vectors[k]) at once, in one pass over the block: one
// system at a time would pass over the whole block (every cache line) once per system.
void PutAll(const std::vector<int>& lanes, const std::vector<const double*>& vectors, int n, int count,
            double* block) {
  const std::size_t k_end = lanes.size();
  for (int i = 0; i < n; ++i) {
    double* row = block + static_cast<std::size_t>(i) * count;
    for (std::size_t k = 0; k < k_end; ++k) row[lanes[k]] = vectors[k][i];
  }
}
void TakeAll(const double* block, const std::vector<int>& lanes, const std::vector<double*>& vectors, int n,
             int count) {
  const std::size_t k_end = lanes.size();
  for (int i = 0; i < n; ++i) {
    const double* row = block + static_cast<std::size_t>(i) * count;
    for (std::size_t k = 0; k < k_end; ++k) vectors[k][i] = row[lanes[k]];
  }
}

}  // namespace

std::vector<GmresResult> LockstepGmres(const LockstepSystems& A, bool transpose,
                                       const std::vector<std::vector<double>>& b,
                                       const LockstepPreconditioner& M, const GmresOptions& options,
                                       std::vector<std::vector<double>>* x_io,
                                       LockstepGmresWorkspace* workspace, const std::vector<char>& skip) {
  const int n = A.n, B = A.count;
  if (static_cast<int>(b.size()) != B || static_cast<int>(x_io->size()) != B ||
      !(skip.empty() || static_cast<int>(skip.size()) == B))
    throw InputError(Cat("lockstep GMRES: a block of ", B, " systems got ", b.size(), " right-hand sides, ",
                         x_io->size(), " guesses and ", skip.size(), " skip flags"));
  for (int k = 0; k < B; ++k)
    if (static_cast<int>(b[k].size()) != n)
      throw InputError(Cat("lockstep GMRES: right-hand side ", k, " has ", b[k].size(), " entries, not ", n));
  const int m = std::max(1, std::min(options.restart, std::max(1, options.max_iterations)));
  LockstepGmresWorkspace local;
  LockstepGmresWorkspace& ws = workspace ? *workspace : local;
  ws.V.resize(B);
  // Two interleaved buffers: `in` holds the preconditioner's input and receives the
  // matrix's output, `mid` the other way round, so an Arnoldi step's z = M⁻¹ v goes to
  // the matrix without a copy. A system that is not running keeps 0 in both (M 0 = A 0 = 0).
  ws.in.assign(static_cast<std::size_t>(n) * B, 0.0);
  ws.mid.assign(static_cast<std::size_t>(n) * B, 0.0);
  double* in = ws.in.data();
  double* mid = ws.mid.data();

  std::vector<Lane> lanes(B);
  auto finish = [&](int k) {
    Lane& L = lanes[k];
    std::copy(L.x.data(), L.x.data() + n, (*x_io)[k].begin());
    L.result.relative_residual = L.beta / L.b_norm;
    L.result.converged = std::isfinite(L.beta) && L.beta <= L.target;
    L.phase = Phase::kDone;
    for (int i = 0; i < n; ++i)
      in[static_cast<std::size_t>(i) * B + k] = mid[static_cast<std::size_t>(i) * B + k] = 0.0;
  };
  // After a true residual: another restart cycle, or the end (Gmres's while condition).
  auto start_cycle_or_finish = [&](int k) {
    Lane& L = lanes[k];
    if (!(L.beta > L.target && L.result.iterations < options.max_iterations)) return finish(k);
    L.V->col(0) = L.r / L.beta;
    L.g.setZero();
    L.g[0] = L.beta;
    L.j = 0;
    L.phase = Phase::kArnoldi;
  };

  for (int k = 0; k < B; ++k) {
    Lane& L = lanes[k];
    std::vector<double>& xk = (*x_io)[k];
    if (static_cast<int>(xk.size()) != n) xk.assign(n, 0.0);
    if (!skip.empty() && skip[k]) {
      L.result.relative_residual = std::numeric_limits<double>::infinity();
      continue;
    }
    L.b_norm = Eigen::Map<const Vec>(b[k].data(), n).norm();
    if (L.b_norm == 0.0) {
      xk.assign(n, 0.0);
      L.result.converged = true;
      continue;
    }
    Eigen::MatrixXd& V = ws.V[k];
    if (V.rows() != n || V.cols() < m + 1) V.resize(n, m + 1);
    L.V = &V;
    L.target = options.tolerance * L.b_norm;
    L.x = Eigen::Map<const Vec>(xk.data(), n);
    L.r.resize(n);
    L.z.resize(n);
    L.w.resize(n);
    L.H = Eigen::MatrixXd::Zero(m + 1, m);
    L.cs.resize(m);
    L.sn.resize(m);
    L.g.resize(m + 1);
    L.y.resize(m);
    L.h.resize(m + 1);
    L.phase = Phase::kUpdate;  // its first matrix product is the initial residual's
    Put(L.x.data(), n, k, B, mid);
  }
  auto residual = [&](int k) {  // r = b − op(A) x, op(A) x in L.r; then the next cycle
    Lane& L = lanes[k];
    L.r = Eigen::Map<const Vec>(b[k].data(), n) - L.r;
    L.beta = L.r.norm();
    start_cycle_or_finish(k);
  };
  ApplyLockstep(A, transpose, mid, in);
  for (int k = 0; k < B; ++k)
    if (lanes[k].phase == Phase::kUpdate) {
      Take(in, n, k, B, lanes[k].r.data());
      residual(k);
    }
  std::vector<int> active;
  std::vector<const double*> sources;
  std::vector<double*> targets;

  auto running = [&] {
    return std::any_of(lanes.begin(), lanes.end(), [](const Lane& L) { return L.phase != Phase::kDone; });
  };
  while (running()) {
    // 1. The preconditioner's input: the newest basis vector, or V y at a cycle's end.
    active.clear();
    sources.clear();
    targets.clear();
    for (int k = 0; k < B; ++k) {
      Lane& L = lanes[k];
      if (L.phase == Phase::kDone) continue;
      active.push_back(k);
      if (L.phase == Phase::kArnoldi) {
        ++L.result.iterations;
        sources.push_back(L.V->col(L.j).data());
        targets.push_back(L.w.data());
      } else {
        const int j = L.j;
        for (int i = j - 1; i >= 0; --i) {  // H y = g (upper triangular)
          double s = L.g[i];
          for (int c = i + 1; c < j; ++c) s -= L.H(i, c) * L.y[c];
          L.y[i] = L.H(i, i) != 0.0 ? s / L.H(i, i) : 0.0;
        }
        L.w.noalias() = L.V->leftCols(j) * L.y.head(j);
        sources.push_back(L.w.data());
        targets.push_back(L.r.data());
      }
    }
    PutAll(active, sources, n, B, in);
    M(in, mid);
    // 2. The matrix's input: z = M⁻¹ v as it is, or the updated x (for its true residual).
    for (int k = 0; k < B; ++k) {
      Lane& L = lanes[k];
      if (L.phase != Phase::kUpdate) continue;
      Take(mid, n, k, B, L.z.data());
      L.x += L.z;
      Put(L.x.data(), n, k, B, mid);
    }
    ApplyLockstep(A, transpose, mid, in);
    TakeAll(in, active, targets, n, B);  // w = op(A) z, or op(A) x into r
    // 3. Each system's own step: orthogonalise and rotate, or take the true residual.
    for (int k = 0; k < B; ++k) {
      Lane& L = lanes[k];
      if (L.phase == Phase::kUpdate) {
        residual(k);
        continue;
      }
      if (L.phase != Phase::kArnoldi) continue;
      Eigen::MatrixXd& V = *L.V;
      Eigen::MatrixXd& H = L.H;
      const int j = L.j;
      // Classical Gram–Schmidt twice, as Gmres (solvers/gmres.cc).
      const auto basis = V.leftCols(j + 1);
      L.h.head(j + 1).noalias() = basis.transpose() * L.w;
      L.w.noalias() -= basis * L.h.head(j + 1);
      const Vec correction = basis.transpose() * L.w;
      L.w.noalias() -= basis * correction;
      H.col(j).head(j + 1) = L.h.head(j + 1) + correction;
      H(j + 1, j) = L.w.norm();
      if (H(j + 1, j) > 0.0) V.col(j + 1) = L.w / H(j + 1, j);
      for (int i = 0; i < j; ++i) {  // previous rotations
        const double t = L.cs[i] * H(i, j) + L.sn[i] * H(i + 1, j);
        H(i + 1, j) = -L.sn[i] * H(i, j) + L.cs[i] * H(i + 1, j);
        H(i, j) = t;
      }
      const double d = std::hypot(H(j, j), H(j + 1, j));
      L.cs[j] = d > 0.0 ? H(j, j) / d : 1.0;
      L.sn[j] = d > 0.0 ? H(j + 1, j) / d : 0.0;
      H(j, j) = d;
      H(j + 1, j) = 0.0;
      L.g[j + 1] = -L.sn[j] * L.g[j];
      L.g[j] = L.cs[j] * L.g[j];
      const bool small = std::abs(L.g[j + 1]) <= 0.5 * L.target || H(j, j) == 0.0;
      L.j = j + 1;
      if (small || L.j >= m || L.result.iterations >= options.max_iterations) L.phase = Phase::kUpdate;
    }
  }
  std::vector<GmresResult> results(B);
  for (int k = 0; k < B; ++k) results[k] = lanes[k].result;
  return results;
}

std::vector<GmresResult> LockstepIluGmres(const LockstepSystems& A, const LockstepIlu0& ilu, bool transpose,
                                          const std::vector<std::vector<double>>& b,
                                          const GmresOptions& options, std::vector<std::vector<double>>* x,
                                          LockstepGmresWorkspace* workspace) {
  if (ilu.count() != A.count)
    throw InputError(Cat("lockstep GMRES: an ILU(0) of ", ilu.count(), " systems for a block of ", A.count));
  std::vector<char> skip(A.count);
  for (int k = 0; k < A.count; ++k) skip[k] = !ilu.usable(k);
  const LockstepPreconditioner M = [&](const double* v, double* out) { ilu.Solve(v, out, transpose); };
  return LockstepGmres(A, transpose, b, M, options, x, workspace, skip);
}

}  // namespace rdfl
