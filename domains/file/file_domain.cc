#include "domains/file/file_domain.h"

#include "domains/common/defaults_for_bases.h"

#include <sys/stat.h>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.h"
#include "core/memory_budget.h"
#include "core/regular_file.h"
#include "domains/common/mle.h"
#include "domains/file/matrix_market.h"

namespace rdfl {

namespace {

// Without dir=PATH the domain reads a built-in 3-state example with the same layout,
// so that it can be created with no options like every other domain (the test suite
// runs every registered domain) and `rdfl gradcheck --domain file` shows it working.
const std::map<std::string, std::string>& ExampleFiles() {
  static const std::map<std::string, std::string> files = {
      {"problem.json", R"({"n": 3, "m": 2, "gamma": 0.9, "tau": 0.3, "terminates": "any"})"},
      {"P_true.mtx",
       "%%MatrixMarket matrix coordinate real general\n6 3 9\n"
       "1 1 0.9\n2 2 0.7\n2 1 0.2\n3 2 0.9\n4 3 0.7\n4 2 0.2\n5 3 0.9\n6 1 0.7\n6 3 0.2\n"},
      {"K_0.mtx",
       "%%MatrixMarket matrix coordinate real general\n6 3 6\n"
       "1 1 0.95\n2 2 0.95\n3 2 0.95\n4 3 0.95\n5 3 0.95\n6 1 0.95\n"},
      {"K_1.mtx",
       "%%MatrixMarket matrix coordinate real general\n6 3 6\n"
       "1 2 0.95\n2 1 0.95\n3 3 0.95\n4 2 0.95\n5 1 0.95\n6 3 0.95\n"},
      {"rewards.mtx",
       "%%MatrixMarket matrix array real general\n6 2\n0\n0\n0\n0\n1\n1\n0.5\n0\n0.5\n0\n0.5\n0\n"},
      {"d0.mtx", "%%MatrixMarket matrix array real general\n3 1\n1\n0\n0\n"},
  };
  return files;
}

// The directory, or the built-in example when dir is empty.
struct Files {
  std::string dir;
  std::string Path(const std::string& name) const {
    return dir.empty() ? "(built-in example)/" + name : dir + "/" + name;
  }
  bool Exists(const std::string& name) const {
    struct stat st;
    return dir.empty() ? ExampleFiles().count(name) > 0 : ::stat(Path(name).c_str(), &st) == 0;
  }
  std::unique_ptr<std::istream> Open(const std::string& name) const {
    if (dir.empty()) {
      const auto it = ExampleFiles().find(name);
      return std::make_unique<std::istringstream>(it == ExampleFiles().end() ? "" : it->second);
    }
    // Read whole through the type check: a FIFO or /dev/zero named as a file would block or never end.
    return std::make_unique<std::istringstream>(ReadRegularFile(Path(name), Path(name)));
  }
  MatrixMarket Read(const std::string& name) const { return ParseMatrixMarket(*Open(name), Path(name)); }
  MatrixMarket ReadSized(const std::string& name, int rows, int cols, const char* what) const {
    MatrixMarket m = Read(name);
    if (m.rows != rows || m.cols != cols)
      throw InputError(
          Cat(Path(name), ": ", what, " must be ", rows, " x ", cols, " (got ", m.rows, " x ", m.cols, ")"));
    return m;
  }
};

// The kernels on the union of their patterns (an entry missing from a kernel is 0).
std::vector<TransitionsD> OnUnionPattern(const std::vector<MatrixMarket>& files, int rows, int cols) {
  std::vector<std::vector<int>> union_rows(rows);
  for (const auto& f : files)
    for (const auto& t : f.entries) union_rows[t.row()].push_back(t.col());
  auto pattern =
      std::make_shared<const SparsityPattern>(SparsityPattern::FromRows(cols, std::move(union_rows)));
  std::vector<TransitionsD> out;
  for (const auto& f : files) {
    TransitionsD K{pattern, std::vector<double>(pattern->nnz(), 0.0)};
    for (const auto& t : f.entries) {
      const int* begin = pattern->col.data() + pattern->row_ptr[t.row()];
      const int* end = pattern->col.data() + pattern->row_ptr[t.row() + 1];
      K.values[std::lower_bound(begin, end, t.col()) - pattern->col.data()] += t.value();
    }
    out.push_back(std::move(K));
  }
  return out;
}

}  // namespace

KernelMixtureModel::KernelMixtureModel(std::vector<TransitionsD> kernels) : kernels_(std::move(kernels)) {
  pattern_ = kernels_.front().pattern;
}

std::vector<std::string> KernelMixtureModel::param_names() const {
  std::vector<std::string> names;
  for (int j = 0; j < num_params(); ++j) names.push_back(Cat("logit_K", j));
  return names;
}

template <class T>
void KernelMixtureModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  using std::exp;
  const int J = num_params();
  double shift = -1e300;
  for (int j = 0; j < J; ++j) shift = std::max(shift, ValueOf(theta[j]));
  std::vector<T> weight(J);
  T sum(0.0);
  for (int j = 0; j < J; ++j) sum += (weight[j] = exp(theta[j] - shift));
  for (int j = 0; j < J; ++j) weight[j] /= sum;
  out.Clear();
  for (int j = 0; j < J; ++j)
    for (int e = 0; e < pattern_->nnz(); ++e)
      if (kernels_[j].values[e] != 0.0) out.Entry(e) += weight[j] * kernels_[j].values[e];
}

RDFL_DEFINE_MODEL_CLASS_SCALARS(KernelMixtureModel)

namespace {

// problem.json's declarations, checked before any matrix is read into memory (files) or
// used (arrays): sizes, γ, τ, and that the declared sizes fit (each state-action row costs
// at least its rewards, P*, the kernels' entries and the solver's share; 1 kB as measured
// for the built-in grid domains, core/memory_budget.h).
void CheckDeclared(const std::string& where, int n, int m, double gamma, double tau) {
  if (n < 1 || m < 1) throw InputError(Cat(where, ": n and m must be >= 1"));
  if (!(gamma > 0.0 && gamma <= 1.0)) throw InputError(Cat(where, ": gamma must be in (0, 1]"));
  if (!(tau > 0.0)) throw InputError(Cat(where, ": tau must be > 0"));
  const double pairs = static_cast<double>(n) * m;
  if (pairs > 2e9)
    throw InputError(Cat(where, ": n*m = ", pairs, " state-action pairs is more than rdfl indexes (2e9)"));
  RefuseIfItCannotFit(Cat(where, ": n = ", n, ", m = ", m), 1000.0 * pairs,
                      Cat(pairs, " state-action pairs at about 1 kB each"), "use a smaller MDP");
}

// problem.json's "terminates": "none", "any" or a list of rows; InputError otherwise.
Termination ParseTermination(const nlohmann::json& value, const std::string& where) {
  if (value.is_string() && value.get<std::string>() == "none") return Termination::None();
  if (value.is_string() && value.get<std::string>() == "any") return Termination::AnyRow();
  if (value.is_array()) {
    std::vector<int> rows;
    for (const auto& row : value) {
      if (!row.is_number_integer())
        throw InputError(Cat(where, ": \"terminates\" lists a row that is not an integer: ", row.dump()));
      rows.push_back(row.get<int>());
    }
    return Termination::Rows(std::move(rows));
  }
  throw InputError(Cat(where, ": \"terminates\" must be \"none\", \"any\" or a list of rows s*m + a (got ",
                       value.dump(), ")"));
}

FileDomainInput ReadFiles(const std::string& dir) {
  const Files files{dir};
  FileDomainInput in;
  in.problem_name = files.Path("problem.json");
  try {
    const nlohmann::json j = nlohmann::json::parse(*files.Open("problem.json"));
    in.n = j.at("n").get<int>();
    in.m = j.at("m").get<int>();
    in.gamma = j.at("gamma").get<double>();
    in.tau = j.at("tau").get<double>();
    if (j.contains("terminates")) in.termination = ParseTermination(j.at("terminates"), in.problem_name);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(Cat(in.problem_name, ": ", e.what(),
                         " (expected {\"n\": int, \"m\": int, \"gamma\": number, \"tau\": number})"));
  }
  // problem.json is checked before any matrix is read, so its errors come first.
  CheckDeclared(in.problem_name, in.n, in.m, in.gamma, in.tau);
  const auto read = [&](const std::string& name) { return NamedMatrix{files.Path(name), files.Read(name)}; };
  in.rewards = read("rewards.mtx");
  in.rewards_label = "rewards.mtx";
  in.d0 = read("d0.mtx");
  in.P_true = read("P_true.mtx");
  for (int k = 0; files.Exists(Cat("K_", k, ".mtx")); ++k) in.kernels.push_back(read(Cat("K_", k, ".mtx")));
  if (in.kernels.empty())
    throw InputError(Cat(files.Path(""), ": no model kernels (expected K_0.mtx, K_1.mtx, ...)"));
  return in;
}

void CheckSize(const NamedMatrix& f, int rows, int cols, const char* what) {
  if (f.matrix.rows != rows || f.matrix.cols != cols)
    throw InputError(Cat(f.name, ": ", what, " must be ", rows, " x ", cols, " (got ", f.matrix.rows, " x ",
                         f.matrix.cols, ")"));
}

}  // namespace

FileDomain::FileDomain(const std::string& dir) : FileDomain(ReadFiles(dir)) {}

FileDomain::FileDomain(const FileDomainInput& in) {
  const std::string& json_path = in.problem_name;
  problem_.num_states = in.n;
  problem_.num_actions = in.m;
  problem_.gamma = in.gamma;
  problem_.tau = in.tau;
  problem_.termination = in.termination;
  const int n = problem_.num_states, m = problem_.num_actions;
  CheckDeclared(json_path, n, m, problem_.gamma, problem_.tau);
  for (int row : in.termination.rows)
    if (row < 0 || row >= n * m)
      throw InputError(Cat(json_path, ": \"terminates\" names row ", row, " outside [0, n*m = ", n * m, ")"));

  const MatrixMarket& rewards = in.rewards.matrix;
  if (rewards.rows != n * m)
    throw InputError(
        Cat(in.rewards.name, ": reward bases must have n*m = ", n * m, " rows (got ", rewards.rows, ")"));
  problem_.rewards = rewards.ToDense();
  for (int k = 0; k < rewards.cols; ++k)
    problem_.basis_names.push_back(Cat("column ", k, " of ", in.rewards_label));
  const MatrixMarket& d0 = in.d0.matrix;
  if (!((d0.rows == n && d0.cols == 1) || (d0.rows == 1 && d0.cols == n)))
    throw InputError(
        Cat(in.d0.name, ": the start distribution must be ", n, " x 1 (got ", d0.rows, " x ", d0.cols, ")"));
  const Eigen::MatrixXd start = d0.ToDense();
  problem_.start = d0.rows == n ? Eigen::VectorXd(start.col(0)) : Eigen::VectorXd(start.row(0).transpose());

  CheckSize(in.P_true, n * m, n, "the true transitions");
  true_ = OnUnionPattern({in.P_true.matrix}, n * m, n).front();
  try {
    ValidateTransitions(true_, m, in.P_true.name);
    CheckTermination(true_, problem_.termination, m, in.P_true.name);
  } catch (const NumericalError& e) {
    throw InputError(e.what());  // a bad file is the user's to fix
  }

  if (in.kernels.empty()) throw InputError("file domain: no model kernels");
  std::vector<MatrixMarket> kernel_files;
  for (const auto& k : in.kernels) {
    CheckSize(k, n * m, n, "a model kernel");
    kernel_files.push_back(k.matrix);
  }
  auto kernels = OnUnionPattern(kernel_files, n * m, n);
  for (std::size_t k = 0; k < kernels.size(); ++k) {
    try {
      ValidateTransitions(kernels[k], m, in.kernels[k].name);
      // A mixture of kernels sums to one in a row only if each kernel does there.
      CheckTermination(kernels[k], problem_.termination, m, in.kernels[k].name);
    } catch (const NumericalError& e) {
      throw InputError(e.what());
    }
  }
  model_ = std::make_unique<KernelMixtureModel>(std::move(kernels));
}

Eigen::VectorXd FileDomain::FitMle(std::uint64_t seed) const {
  // Exact expected counts, no sampling: P*(s' | s, a) on the model's pattern, skipping
  // entries no kernel can produce (their likelihood would be zero for every θ).
  const auto& pat = *model_->pattern();
  std::vector<double> counts(pat.nnz(), 0.0);
  for (int row = 0; row < pat.rows; ++row)
    for (int e = true_.pattern->row_ptr[row]; e < true_.pattern->row_ptr[row + 1]; ++e)
      for (int f = pat.row_ptr[row]; f < pat.row_ptr[row + 1]; ++f) {
        if (pat.col[f] != true_.pattern->col[e]) continue;
        bool reachable = false;
        for (const auto& K : model_->kernels()) reachable = reachable || K.values[f] > 0.0;
        if (reachable) counts[f] += true_.values[e];
      }
  AdamOptions adam;
  adam.iterations = 300;
  adam.learning_rate = 0.05;
  return FitCountsMle(*model_, counts, adam, seed);
}

DomainDefaults FileDomain::defaults() const { return DefaultsForBases(defaults_, problem_.num_bases()); }

}  // namespace rdfl
