// experiments/report/aggregate.h: rows finished in any order (parallel cells, --jobs 2)
// aggregate to per-seed lists in seed order, on the main P(w) and on every --eval-pw
// region, so paired RDF − DF differences pair the same seeds.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <vector>

#include "experiments/report/aggregate.h"
#include "experiments/reproduce/reproduce.h"

namespace {

nlohmann::json Row(const std::string& method, int seed, double lambda) {
  // Values that encode the seed, so a list in the wrong order is visible.
  const double base = (method == "df" ? 100.0 : 200.0) + seed;
  return {{"method", method},
          {"lambda", method == "rdf" ? nlohmann::json(lambda) : nlohmann::json(nullptr)},
          {"w_train", 1.0},
          {"pw", "uniform:0.5:1"},
          {"seed_index", seed},
          {"J_train", base},
          {"J_avg", base + 0.5},
          {"per_w", nlohmann::json::array({{{"w", 0.5}, {"J", base}}})},
          {"regions", nlohmann::json::array({{{"pw", "uniform:0.75:1"}, {"J_avg", base + 0.25}},
                                             {{"pw", "uniform:0:1"}, {"J_avg", base + 0.75}}})}};
}

}  // namespace

TEST_CASE("aggregated per-seed lists are in seed order for every region, whatever the row order") {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<nlohmann::json> rows;
    for (int seed = 0; seed < 10; ++seed) {
      rows.push_back(Row("df", seed, 0));
      rows.push_back(Row("rdf", seed, 1.0));
    }
    std::shuffle(rows.begin(), rows.end(), rng);
    const auto groups = rdfl::Aggregate(rows);
    REQUIRE(groups.size() == 1);
    for (const auto& m : groups.begin()->second) {
      INFO(m.label() << " trial " << trial);
      REQUIRE(m.J_avg_regions.size() == 2);
      CHECK(m.region_pw == std::vector<std::string>{"uniform:0.75:1", "uniform:0:1"});
      const double base = m.method == "df" ? 100.0 : 200.0;
      for (int seed = 0; seed < 10; ++seed) {
        CHECK(m.seed_index[seed] == seed);
        CHECK(m.J_train.values[seed] == base + seed);
        CHECK(m.J_avg.values[seed] == base + seed + 0.5);
        CHECK(m.J_avg_regions[0].values[seed] == base + seed + 0.25);
        CHECK(m.J_avg_regions[1].values[seed] == base + seed + 0.75);
      }
    }
  }
}

TEST_CASE("aggregated mean returns at each w are bit-identical whatever the row order") {
  // Per-seed returns of very different magnitudes: a floating-point sum of them depends
  // on the order of its terms, so a mean taken in completion order (--jobs 2) would not
  // repeat from run to run.
  const auto row = [](int seed) {
    const double J = (seed % 2 ? -1.0 : 1.0) * std::pow(10.0, 4 * (seed % 5)) + 0.1 * seed;
    nlohmann::json r = Row("df", seed, 0);
    r["per_w"] = nlohmann::json::array({{{"w", 0.5}, {"J", J}}, {{"w", 1.0}, {"J", J / 3.0}}});
    return r;
  };
  std::vector<nlohmann::json> rows;
  for (int seed = 0; seed < 10; ++seed) rows.push_back(row(seed));
  const std::vector<double> in_order = rdfl::Aggregate(rows).begin()->second.front().J_at_w;
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    std::shuffle(rows.begin(), rows.end(), rng);
    const std::vector<double> shuffled = rdfl::Aggregate(rows).begin()->second.front().J_at_w;
    INFO("trial ", trial);
    REQUIRE(shuffled.size() == 2);
    CHECK(shuffled[0] == in_order[0]);  // exact: the same terms in the same (seed) order
    CHECK(shuffled[1] == in_order[1]);
  }
}

TEST_CASE(
    "reproduce reads rows in cell order: per-seed lists and sums repeat whatever the completion order") {
  // Rows as results.jsonl holds them after --jobs 2: cells in completion order.
  std::vector<nlohmann::json> rows;
  for (int seed = 0; seed < 10; ++seed) {
    rows.push_back(Row("df", seed, 0));
    rows.push_back(Row("rdf", seed, 1.0));
  }
  for (std::size_t i = 0; i < rows.size(); ++i) rows[i]["index"] = (i % 2) * 10 + i / 2;  // df 0…9, rdf 10…19
  const std::vector<nlohmann::json> ordered = rdfl::RowsInCellOrder(rows);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    std::shuffle(rows.begin(), rows.end(), rng);
    const auto again = rdfl::RowsInCellOrder(rows);
    REQUIRE(again.size() == ordered.size());
    for (std::size_t i = 0; i < again.size(); ++i) {
      CHECK(again[i]["index"] == static_cast<int>(i));
      CHECK(again[i] == ordered[i]);
    }
  }
}
