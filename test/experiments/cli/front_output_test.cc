// `rdfl front`'s hypervolume of the exact CCS (experiments/cli/front_output.h): the default
// reference point follows its rule, the value equals an inclusion–exclusion over the JSON's
// own entries (independent of mo_metrics' algorithm), and a bad --hv-reference is one line
// naming the flag.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <algorithm>
#include <nlohmann/json.hpp>

#include "test/test_util.h"

using rdfl::test::CheckOneLineInputError;
using rdfl::test::RunRdfl;

namespace {

std::vector<Eigen::VectorXd> EntryValues(const nlohmann::json& j) {
  std::vector<Eigen::VectorXd> values;
  for (const auto& e : j.at("entries")) {
    const auto v = e.at("value").get<std::vector<double>>();
    values.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  }
  return values;
}

double InclusionExclusion(const std::vector<Eigen::VectorXd>& points, const Eigen::VectorXd& reference) {
  const int n = static_cast<int>(points.size());
  double volume = 0.0;
  for (int mask = 1; mask < (1 << n); ++mask) {
    Eigen::VectorXd corner = Eigen::VectorXd::Constant(reference.size(), 1e300);
    int size = 0;
    for (int i = 0; i < n; ++i)
      if ((mask >> i) & 1) corner = corner.cwiseMin(points[i]), ++size;
    double box = 1.0;
    for (Eigen::Index k = 0; k < reference.size(); ++k) box *= std::max(0.0, corner[k] - reference[k]);
    volume += (size % 2 ? 1.0 : -1.0) * box;
  }
  return volume;
}

}  // namespace

TEST_CASE("front: the CCS's hypervolume, default and given reference points, on K = 2 and K = 3 domains") {
  for (const std::string domain : {"deep-sea-treasure", "resource-gathering"}) {
    INFO(domain);
    const auto r = RunRdfl("front --domain " + domain + " --json");
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    const std::vector<Eigen::VectorXd> values = EntryValues(j);
    REQUIRE(!values.empty());
    REQUIRE(values.size() <= 16);  // inclusion–exclusion below is 2^n
    const auto ref = j.at("hypervolume_reference").get<std::vector<double>>();
    REQUIRE(ref.size() == static_cast<std::size_t>(values.front().size()));
    const Eigen::VectorXd reference = Eigen::Map<const Eigen::VectorXd>(ref.data(), ref.size());
    // The default rule: per basis, the lowest entry minus a tenth of the range (1 if none).
    for (Eigen::Index k = 0; k < reference.size(); ++k) {
      double low = values.front()[k], high = low;
      for (const auto& v : values) low = std::min(low, v[k]), high = std::max(high, v[k]);
      CHECK(reference[k] == doctest::Approx(low - (high > low ? 0.1 * (high - low) : 1.0)).epsilon(1e-15));
    }
    const double hv = j.at("hypervolume").get<double>();
    CHECK(hv > 0.0);
    CHECK(hv == doctest::Approx(InclusionExclusion(values, reference)).epsilon(1e-12));
    // A given reference: the best entry's own coordinates as the reference leave nothing above.
    std::string above;
    for (Eigen::Index k = 0; k < reference.size(); ++k) {
      double high = values.front()[k];
      for (const auto& v : values) high = std::max(high, v[k]);
      above += (k ? "/" : "") + std::to_string(high + 1.0);
    }
    const auto none =
        nlohmann::json::parse(RunRdfl("front --domain " + domain + " --json --hv-reference " + above).out);
    CHECK(none.at("hypervolume").get<double>() == 0.0);
  }
  for (const std::string bad : {"0/0", "0/x/0", "0/nan/0", "0/inf/0", "0//0", "''", "-1e308/-1e308/-1e308"})
    CheckOneLineInputError(RunRdfl("front --domain resource-gathering --hv-reference " + bad),
                           "--hv-reference");
}
