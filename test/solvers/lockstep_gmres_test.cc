// Lockstep solves (solvers/lockstep_systems.h, lockstep_ilu0.h, lockstep_gmres.h): B state
// systems I − γ Π_b P with one pattern solved side by side must give each system exactly
// what the single-system kernels give it alone, whatever B and whichever systems share the
// block, with per-system convergence, budgets and preconditioner failures.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <string>

#include "core/error.h"
#include "solvers/gmres.h"
#include "solvers/ilu0.h"
#include "solvers/lockstep_gmres.h"
#include "solvers/lockstep_ilu0.h"
#include "solvers/lockstep_systems.h"
#include "solvers/state_system.h"

using namespace rdfl;

namespace {

constexpr int kActions = 4;

// Random transitions of an N × N grid world: every (state, action) row spreads its mass
// over the 5-point neighbourhood with random weights (the navigation domain's shape).
TransitionsD GridTransitions(int N, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.05, 1.0);
  std::vector<std::vector<int>> rows(N * N * kActions);
  for (int s = 0; s < N * N; ++s) {
    const int x = s % N, y = s / N;
    std::vector<int> nb{s};
    if (y > 0) nb.push_back(s - N);
    if (x > 0) nb.push_back(s - 1);
    if (x + 1 < N) nb.push_back(s + 1);
    if (y + 1 < N) nb.push_back(s + N);
    for (int a = 0; a < kActions; ++a) rows[s * kActions + a] = nb;
  }
  TransitionsD P;
  P.pattern = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(N * N, rows));
  P.values.resize(P.pattern->nnz());
  for (int i = 0; i < P.pattern->rows; ++i) {
    double sum = 0.0;
    for (int e = P.pattern->row_ptr[i]; e < P.pattern->row_ptr[i + 1]; ++e) sum += (P.values[e] = u(rng));
    for (int e = P.pattern->row_ptr[i]; e < P.pattern->row_ptr[i + 1]; ++e) P.values[e] /= sum;
  }
  return P;
}

// A random soft policy: softmax of Gaussian logits of scale `spread` per state.
Eigen::VectorXd RandomPolicy(int states, double spread, std::mt19937& rng) {
  std::normal_distribution<double> z(0.0, spread);
  Eigen::VectorXd pi(states * kActions);
  for (int s = 0; s < states; ++s) {
    double sum = 0.0;
    for (int a = 0; a < kActions; ++a) sum += (pi[s * kActions + a] = std::exp(z(rng)));
    for (int a = 0; a < kActions; ++a) pi[s * kActions + a] /= sum;
  }
  return pi;
}

// `count` systems I − γ_b Π_b P of one grid (one pattern), γ_b from `gammas` in turn.
struct Systems {
  std::vector<CsrMatrix> A;
  std::vector<std::vector<double>> b;
};
Systems MakeSystems(int N, const std::vector<double>& gammas, unsigned seed) {
  std::mt19937 rng(seed);
  const TransitionsD P = GridTransitions(N, rng);
  const StateSystem system(P.pattern, kActions);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Systems out;
  for (double gamma : gammas) {
    out.A.emplace_back();
    system.Assemble(P, RandomPolicy(N * N, 2.0, rng), gamma, &out.A.back());
    out.b.emplace_back(N * N);
    for (double& v : out.b.back()) v = u(rng);
  }
  return out;
}

LockstepSystems Block(const Systems& s, const std::vector<int>& members) {
  std::vector<const CsrMatrix*> pointers;
  for (int k : members) pointers.push_back(&s.A[k]);
  return LockstepSystems::Interleave(pointers, "test block");
}

std::vector<double> Interleaved(const std::vector<std::vector<double>>& v) {
  const int B = static_cast<int>(v.size()), n = static_cast<int>(v[0].size());
  std::vector<double> out(static_cast<std::size_t>(n) * B);
  for (int b = 0; b < B; ++b)
    for (int i = 0; i < n; ++i) out[static_cast<std::size_t>(i) * B + b] = v[b][i];
  return out;
}

std::vector<double> Lane(const std::vector<double>& block, int b, int B) {
  std::vector<double> out(block.size() / B);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = block[i * B + b];
  return out;
}

double RelativeDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0, s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    s = std::max(s, std::abs(b[i]));
  }
  return d / std::max(s, 1e-300);
}

// The present path for one system: its own ILU(0) and GMRES.
GmresResult SingleSolve(const CsrMatrix& A, bool transpose, const std::vector<double>& b,
                        const GmresOptions& options, std::vector<double>* x) {
  Ilu0 ilu;
  REQUIRE(ilu.Factorize(A));
  const Preconditioner M = [&](const double* v, double* out) { ilu.Solve(v, out, transpose); };
  return Gmres(A, transpose, b, M, options, x);
}

const std::vector<double> kMixedGammas{0.5, 0.9, 0.99, 0.999, 0.7, 0.95, 0.3, 0.995};

}  // namespace

TEST_CASE("lockstep systems: interleaving keeps each system and refuses a block of two patterns") {
  const Systems s = MakeSystems(5, {0.9, 0.8, 0.7}, 1);
  const LockstepSystems block = Block(s, {0, 1, 2});
  CHECK(block.count == 3);
  for (int b = 0; b < 3; ++b) {
    const CsrMatrix back = block.System(b);
    CHECK(back.row_ptr == s.A[b].row_ptr);
    CHECK(back.col == s.A[b].col);
    CHECK(back.val == s.A[b].val);
  }
  const Systems other = MakeSystems(6, {0.9}, 2);
  CHECK_THROWS_AS(LockstepSystems::Interleave({&s.A[0], &other.A[0]}, "test"), InputError);
  CHECK_THROWS_AS(LockstepSystems::Interleave({}, "test"), InputError);
}

TEST_CASE("lockstep systems: op(A_b) x_b and the ILU(0) solves equal the single-system kernels bit for bit") {
  const Systems s = MakeSystems(9, kMixedGammas, 3);
  for (int B : {1, 3, 4, 8}) {
    std::vector<int> members;
    for (int k = 0; k < B; ++k) members.push_back((k * 3 + 1) % 8);
    const LockstepSystems block = Block(s, members);
    std::vector<std::vector<double>> rhs;
    for (int k : members) rhs.push_back(s.b[k]);
    const std::vector<double> x = Interleaved(rhs);
    LockstepIlu0 ilu;
    REQUIRE(ilu.Factorize(block) == B);
    for (bool transpose : {false, true}) {
      INFO("B = ", B, ", transpose ", transpose);
      std::vector<double> y(x.size()), z(x.size());
      ApplyLockstep(block, transpose, x.data(), y.data());
      ilu.Solve(x.data(), z.data(), transpose);
      for (int b = 0; b < B; ++b) {
        const CsrMatrix& A = s.A[members[b]];
        std::vector<double> single(A.n), single_ilu(A.n);
        Apply(A, transpose, s.b[members[b]].data(), single.data());
        CHECK(Lane(y, b, B) == single);
        Ilu0 one;
        REQUIRE(one.Factorize(A));
        one.Solve(s.b[members[b]].data(), single_ilu.data(), transpose);
        CHECK(Lane(z, b, B) == single_ilu);
      }
    }
  }
}

TEST_CASE("lockstep GMRES: each system equals single-system GMRES, for any B and any companions") {
  const Systems s = MakeSystems(12, kMixedGammas, 4);  // 144 unknowns, γ from 0.3 to 0.999
  const GmresOptions options{1e-13, 300, 10};          // short restarts: systems restart at different steps
  for (bool transpose : {false, true}) {
    std::vector<std::vector<double>> single_x(8);
    std::vector<GmresResult> single(8);
    for (int k = 0; k < 8; ++k) single[k] = SingleSolve(s.A[k], transpose, s.b[k], options, &single_x[k]);
    // Mixed convergence speeds: the counts differ by several restart cycles.
    int fewest = 1 << 30, most = 0;
    for (const GmresResult& r : single) {
      REQUIRE(r.converged);
      fewest = std::min(fewest, r.iterations);
      most = std::max(most, r.iterations);
    }
    REQUIRE(most >= fewest + 2 * options.restart);
    for (int B : {1, 3, 4, 8}) {
      for (int shift : {0, 5}) {  // two different sets of companions for each system
        std::vector<int> members;
        for (int k = 0; k < B; ++k) members.push_back((k + shift) % 8);
        INFO("transpose ", transpose, ", B = ", B, ", first member ", members[0]);
        const LockstepSystems block = Block(s, members);
        LockstepIlu0 ilu;
        REQUIRE(ilu.Factorize(block) == B);
        std::vector<std::vector<double>> rhs, x(B);
        for (int k : members) rhs.push_back(s.b[k]);
        const std::vector<GmresResult> r = LockstepIluGmres(block, ilu, transpose, rhs, options, &x);
        for (int b = 0; b < B; ++b) {
          const int k = members[b];
          CHECK(r[b].converged);
          CHECK(r[b].iterations == single[k].iterations);
          CHECK(RelativeDifference(x[b], single_x[k]) <= 1e-10);
          // Independent of B and of the companions: the same bits as the system's B = 1 run.
          CHECK(x[b] == single_x[k]);
          CHECK(r[b].relative_residual == single[k].relative_residual);
        }
      }
    }
  }
}

TEST_CASE("lockstep GMRES: a system that misses its budget is reported, the others are unaffected") {
  const Systems s = MakeSystems(12, kMixedGammas, 5);
  const int restart = 7;  // a budget that ends inside a restart cycle
  const GmresOptions generous{1e-13, 2000, restart};
  std::vector<int> counts(8);
  std::vector<std::vector<double>> alone(8);
  for (int k = 0; k < 8; ++k) {
    std::vector<double> x;
    counts[k] = SingleSolve(s.A[k], false, s.b[k], generous, &x).iterations;
  }
  const int hard = static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  int budget = 0;
  for (int k = 0; k < 8; ++k)
    if (k != hard) budget = std::max(budget, counts[k]);
  if (budget % restart == 0) ++budget;
  REQUIRE(counts[hard] > budget);  // the budget lets every system but `hard` converge
  const GmresOptions tight{1e-13, budget, restart};
  for (int k = 0; k < 8; ++k) SingleSolve(s.A[k], false, s.b[k], tight, &alone[k]);
  for (int B : {3, 8}) {
    std::vector<int> members;
    for (int k = 0; k < B; ++k) members.push_back((hard + k) % 8);  // `hard` first
    INFO("B = ", B);
    const LockstepSystems block = Block(s, members);
    LockstepIlu0 ilu;
    REQUIRE(ilu.Factorize(block) == B);
    std::vector<std::vector<double>> rhs, x(B);
    for (int k : members) rhs.push_back(s.b[k]);
    const std::vector<GmresResult> r = LockstepIluGmres(block, ilu, false, rhs, tight, &x);
    CHECK_FALSE(r[0].converged);
    CHECK(r[0].iterations == budget);
    CHECK(r[0].relative_residual > tight.tolerance);
    for (int b = 0; b < B; ++b) {
      if (b > 0) CHECK(r[b].converged);
      CHECK(x[b] == alone[members[b]]);
    }
  }
}

TEST_CASE("lockstep GMRES: a zero pivot or a zero right-hand side in one system leaves the others alone") {
  Systems s = MakeSystems(8, {0.9, 0.95, 0.99, 0.8}, 6);
  const GmresOptions options{1e-13, 300, 60};
  std::vector<std::vector<double>> alone(4);
  for (int k = 0; k < 4; ++k) SingleSolve(s.A[k], true, s.b[k], options, &alone[k]);
  // System 1: A(0, 0) = 0 is ILU(0)'s first pivot. System 2: b = 0.
  for (int e = s.A[1].row_ptr[0]; e < s.A[1].row_ptr[1]; ++e)
    if (s.A[1].col[e] == 0) s.A[1].val[e] = 0.0;
  Ilu0 single;
  CHECK_FALSE(single.Factorize(s.A[1]));
  s.b[2].assign(s.b[2].size(), 0.0);
  const LockstepSystems block = Block(s, {0, 1, 2, 3});
  LockstepIlu0 ilu;
  CHECK(ilu.Factorize(block) == 3);
  CHECK_FALSE(ilu.usable(1));
  std::vector<std::vector<double>> x(4, std::vector<double>(s.A[0].n, 0.5));
  const std::vector<double> guess = x[1];
  const std::vector<GmresResult> r = LockstepIluGmres(block, ilu, true, s.b, options, &x);
  CHECK_FALSE(r[1].converged);
  CHECK(r[1].iterations == 0);
  CHECK(x[1] == guess);  // not touched
  CHECK(r[2].converged);
  CHECK(r[2].iterations == 0);
  CHECK(x[2] == std::vector<double>(s.A[2].n, 0.0));
  for (int b : {0, 3}) {
    CHECK(r[b].converged);
    CHECK(RelativeDifference(x[b], alone[b]) <= 1e-10);
  }
}

TEST_CASE("lockstep ILU(0): a pattern without a diagonal entry fails every system, as Ilu0 fails") {
  // Row 0 of [[0, 1], [1, 1]] has no (0, 0) entry: the pattern property fails the block.
  CsrMatrix A;
  A.n = 2;
  A.row_ptr = {0, 1, 3};
  A.col = {1, 0, 1};
  A.val = {1.0, 1.0, 1.0};
  Ilu0 single;
  CHECK_FALSE(single.Factorize(A));
  const LockstepSystems block = LockstepSystems::Interleave({&A, &A, &A}, "test");
  LockstepIlu0 ilu;
  CHECK(ilu.Factorize(block) == 0);
  std::vector<std::vector<double>> x(3);
  const std::vector<std::vector<double>> b(3, std::vector<double>{1.0, 2.0});
  for (const GmresResult& r : LockstepIluGmres(block, ilu, false, b, GmresOptions{}, &x)) {
    CHECK_FALSE(r.converged);
    CHECK(r.iterations == 0);
  }
}

TEST_CASE("lockstep GMRES: mismatched right-hand sides and guesses are refused") {
  const Systems s = MakeSystems(4, {0.9, 0.8}, 7);
  const LockstepSystems block = Block(s, {0, 1});
  LockstepIlu0 ilu;
  REQUIRE(ilu.Factorize(block) == 2);
  std::vector<std::vector<double>> x(2);
  CHECK_THROWS_AS(LockstepIluGmres(block, ilu, false, {s.b[0]}, GmresOptions{}, &x), InputError);
  CHECK_THROWS_AS(LockstepIluGmres(block, ilu, false, {s.b[0], {1.0}}, GmresOptions{}, &x), InputError);
  LockstepIlu0 three;
  REQUIRE(three.Factorize(Block(MakeSystems(4, {0.9, 0.8, 0.7}, 7), {0, 1, 2})) == 3);
  CHECK_THROWS_AS(LockstepIluGmres(block, three, false, s.b, GmresOptions{}, &x), InputError);
}
