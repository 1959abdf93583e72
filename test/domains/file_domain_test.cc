// The "file" domain (domains/file/): a tiny MDP written here as Matrix Market files is
// loaded, its kernel mixture is a valid, gradient-checked model that trains with DF and
// RDF, and malformed files are one-line errors naming the file and line.
#include <doctest/doctest.h>

#include <unistd.h>
#include <cstdlib>
#include <fstream>
#include <string>

#include "core/model_validation.h"
#include "core/registry.h"
#include "domains/builtin.h"
#include "domains/file/matrix_market.h"
#include "test/test_util.h"

using rdfl::test::MessageOf;
using rdfl::test::RunRdfl;

namespace {

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// n = 3 states on a ring, m = 2 actions (stay, advance); 6 rows.
std::string WriteTinyMdp() {
  static int counter = 0;
  const std::string dir = rdfl::Cat(rdfl::test::Scratch("file_domain_"), counter++);
  if (std::system(("mkdir -p " + dir).c_str()) != 0) throw std::runtime_error("mkdir " + dir);
  Write(dir + "/problem.json", R"({"n": 3, "m": 2, "gamma": 0.9, "tau": 0.3, "terminates": "any"})");
  Write(dir + "/P_true.mtx",
        "%%MatrixMarket matrix coordinate real general\n% true: advance mostly works\n6 3 9\n"
        "1 1 0.9\n2 2 0.7\n2 1 0.2\n3 2 0.9\n4 3 0.7\n4 2 0.2\n5 3 0.9\n6 1 0.7\n6 3 0.2\n");
  Write(dir + "/K_0.mtx",  // a kernel believing that action 0 stays and action 1 advances
        "%%MatrixMarket matrix coordinate real general\n6 3 6\n1 1 0.95\n2 2 0.95\n3 2 0.95\n4 3 0.95\n5 3 "
        "0.95\n6 1 0.95\n");
  Write(dir + "/K_1.mtx",  // the actions swapped, in array form (column-major)
        "%%MatrixMarket matrix array real general\n6 3\n"
        "0\n0.95\n0\n0\n0.95\n0\n"
        "0.95\n0\n0\n0.95\n0\n0\n"
        "0\n0\n0.95\n0\n0\n0.95\n");
  Write(dir + "/rewards.mtx",
        "%%MatrixMarket matrix array real general\n6 2\n0\n0\n0\n0\n1\n1\n0.5\n0\n0.5\n0\n0.5\n0\n");
  Write(dir + "/d0.mtx", "%%MatrixMarket matrix array real general\n3 1\n1\n0\n0\n");
  return dir;
}

std::unique_ptr<rdfl::Domain> Load(const std::string& dir) {
  rdfl::RegisterBuiltinDomains();
  rdfl::DomainConfig config;
  config.Set("dir", dir);
  return rdfl::DomainRegistry::Global().Create("file", config);
}

}  // namespace

TEST_CASE("file domain: loads the files and the model is the softmax mixture on the union pattern") {
  const std::string dir = WriteTinyMdp();
  const auto domain = Load(dir);
  CHECK(domain->problem().num_states == 3);
  CHECK(domain->problem().num_bases() == 2);
  CHECK(domain->problem().gamma == 0.9);
  const auto& model = domain->model();
  CHECK(model.num_params() == 2);
  CHECK(model.pattern()->nnz() == 12);  // K_0 ∪ K_1: {s, s+1} in every row
  const rdfl::TransitionsD P = model.Evaluate(Eigen::Vector2d(0.0, 0.0));  // the uniform mixture
  CHECK(P.view().coeff(0, 0) == doctest::Approx(0.475));
  CHECK(P.view().coeff(0, 1) == doctest::Approx(0.475));
  CHECK(P.view().coeff(0, 2) == doctest::Approx(0.0));
  CHECK(P.view().coeff(1, 1) == doctest::Approx(0.475));
  CHECK_NOTHROW(rdfl::ValidateDomainModel(*domain, "file"));
  const Eigen::VectorXd mle = domain->FitMle(0);
  CHECK(mle[0] > mle[1]);  // the truth is closer to K_0 (action 1 advances)
}

TEST_CASE("file domain: gradcheck passes and it trains with DF and RDF") {
  const std::string opt = " --domain file --domain-option dir=" + WriteTinyMdp();
  const auto check = RunRdfl("gradcheck" + opt + " --theta 0.3,-0.2");
  INFO(check.out, check.err);
  CHECK(check.status == 0);
  for (const char* method : {"df", "rdf"}) {
    const auto train =
        RunRdfl(std::string("train") + opt + " --method " + method + " --iterations 3 --restarts 1");
    INFO(method, train.err);
    CHECK(train.status == 0);
  }
}

TEST_CASE("file domain: malformed files are one-line errors naming file and line") {
  const std::string dir = WriteTinyMdp();
  const auto message = [&](const std::string& file, const std::string& text) {
    Write(dir + "/" + file, text);
    return MessageOf<rdfl::InputError>([&] { rdfl::ReadMatrixMarket(dir + "/" + file); });
  };
  CHECK(message("x.mtx", "%%MatrixMarket matrix coordinate complex general\n1 1 1\n1 1 1\n") ==
        dir + "/x.mtx:1: unsupported field 'complex' (accepted: real)");
  CHECK(message("x.mtx", "%%MatrixMarket matrix coordinate real symmetric\n1 1 1\n1 1 1\n") ==
        dir + "/x.mtx:1: unsupported symmetry 'symmetric' (accepted: general)");
  CHECK(message("x.mtx", "hello\n") ==
        dir + "/x.mtx:1: expected the header '%%MatrixMarket matrix coordinate|array real general'");
  CHECK(message("x.mtx", "%%MatrixMarket matrix coordinate real general\n%c\n2 2 1\n3 1 0.5\n") ==
        dir + "/x.mtx:4: entry (3, 1) is outside the 2 x 2 matrix (indices are 1-based)");
  CHECK(message("x.mtx", "%%MatrixMarket matrix coordinate real general\n2 2 2\n1 1 0.5\n") ==
        dir + "/x.mtx:3: the file ends after 1 of 2 entries");
  CHECK(message("x.mtx", "%%MatrixMarket matrix array real general\n2 1\n0.5\nabc\n") ==
        dir + "/x.mtx:4: expected one value per line");
  CHECK(message("x.mtx", "%%MatrixMarket matrix coordinate real general\n2 x 1\n") ==
        dir + "/x.mtx:2: expected the size line 'rows cols entries' (positive integers)");
  // Through the CLI: a kernel with the wrong shape, a kernel that is not a distribution,
  // a missing directory.
  Write(dir + "/K_1.mtx", "%%MatrixMarket matrix coordinate real general\n6 2 1\n1 1 0.5\n");
  auto r = RunRdfl("gradcheck --domain file --domain-option dir=" + dir);
  CHECK(r.status == 2);
  CHECK(r.err.find(dir + "/K_1.mtx: a model kernel must be 6 x 3 (got 6 x 2)") != std::string::npos);
  Write(dir + "/K_1.mtx", "%%MatrixMarket matrix coordinate real general\n6 3 2\n1 1 0.7\n1 2 0.7\n");
  r = RunRdfl("gradcheck --domain file --domain-option dir=" + dir);
  CHECK(r.status == 2);
  CHECK(r.err.find(dir + "/K_1.mtx: row s=0, a=0 sums to 1.4 > 1") != std::string::npos);
  r = RunRdfl("gradcheck --domain file --domain-option dir=/nonexistent/mdp");
  CHECK(r.status == 2);
  CHECK(r.err.find("/nonexistent/mdp/problem.json: cannot read the file") != std::string::npos);
  // Without dir, the built-in example with the same layout (so every-domain tests run it).
  r = RunRdfl("gradcheck --domain file");
  CHECK(r.status == 0);
}
