#pragma once
// Aggregates sweep rows over seeds: for every (method, λ, w_train, P(w)) group the mean,
// standard deviation and per-seed values of J(w_train) and J(avg), and the mean return
// at each test preference.
#include <Eigen/Core>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

namespace rdfl {

struct Stat {
  std::vector<double> values;  // by seed index
  double mean() const;
  double stddev() const;  // sample standard deviation (n − 1); 0 for one value
  double stderror() const { return values.size() > 1 ? stddev() / std::sqrt(values.size()) : 0.0; }
};

struct GroupKey {
  std::string w_train;  // as the rows hold it, in JSON ("1", "[0.2,0.3,0.5]")
  std::string pw;
  // The values of the sweep's `--axis`es and several `--domain`s ("domain=toy, tau=0.1"), as
  // the row's "axes" holds them; empty for a sweep without axes.
  std::string setting;
  bool operator<(const GroupKey& o) const {
    return std::tie(setting, w_train, pw) < std::tie(o.setting, o.w_train, o.pw);
  }
  bool operator==(const GroupKey& o) const { return !(*this < o) && !(o < *this); }
};

// The group a sweep row belongs to.
GroupKey GroupKeyOf(const nlohmann::json& row);
// "domain=toy, tau=0.1, w_train = 1, P(w) = uniform:0.5:1": the group in titles and tables.
std::string GroupTitle(const GroupKey& key);

struct MethodStats {
  std::string method;  // "df", "mle", "true", "rdf"
  double lambda = 0.0;
  Stat J_train, J_avg;
  // J(avg) on each `--eval-pw` region of the rows ("regions"), in the rows' region order.
  std::vector<Stat> J_avg_regions;
  std::vector<std::string> region_pw;
  // Every Stat above lists its values in the order of seed_index, sorted ascending, so the
  // i-th value of two methods is the same seed (paired differences need it).
  std::vector<int> seed_index;
  std::vector<double> w;                  // test preferences: the weight of basis 0 (w itself for K = 2)
  std::vector<Eigen::VectorXd> w_points;  // the same test preferences, K entries each
  std::vector<double> J_at_w;             // mean over seeds at each w
  std::vector<Stat> J_w;                  // the per-seed returns at each w (seed order), for bands
  int num_bases = 2;
  // The reward bases' names when every row of the method gives the same K names (rows
  // written before 0.x's "basis_names", or disagreeing rows: empty), for figure labels.
  std::vector<std::string> basis_names;
  // Multi-objective metrics (docs/sweeps.md), per seed, over the rows that carry per-basis
  // returns (row schema 2; `rows_without_returns` counts the others): the expected utility
  // over P(w) and, for K <= 3, the hypervolume of the cell's deployed vector returns at the
  // test preferences against the group's reference point (the same for every method).
  Stat EUM, hypervolume;
  int rows_without_returns = 0;
  // Regret against the true MDP's exact CCS (experiments/method/regret.h), per seed: the
  // expectation over P(w) by the row's rule, the worst case over its support, and the
  // fraction captured (its values only when every row has one). Empty when any row of the
  // method lacks a "regret" object (LQR domains, rows written before it existed), counted
  // in rows_without_regret.
  Stat regret, worst_regret, captured;
  int rows_without_regret = 0;
  std::string label() const;  // "df", "rdf λ=1"
};

// For each (axis values, w_train, P(w)) group, its methods sorted (df, mle, true, then rdf by λ).
std::map<GroupKey, std::vector<MethodStats>> Aggregate(const std::vector<nlohmann::json>& rows);

// The hypervolume reference point of a group: per basis, the worst return any cell of the
// group deployed at any test preference, less a tenth of that basis's range (one return
// unit when the range is 0), so that every cell's points dominate it. Empty when no row
// carries per-basis returns.
Eigen::VectorXd HypervolumeReference(const std::vector<nlohmann::json>& group_rows);
// Up to the benchmark domains' K (fruit-tree: 6), where WFG takes milliseconds for the tens
// of points of a group (experiments/bench/hypervolume_benchmarks.cc); beyond, none is written.
constexpr int kMaxHypervolumeBases = 6;

// A group's w_train as --w-train spells it: "1", "0.2/0.3/0.5" (titles, tables).
std::string DisplayPreference(const std::string& w_train_json);

// The entry of `method` in a group (nullptr if none), and the RDF entry with the best
// mean J(avg): the paper's λ search, as the tables and figures choose it.
const MethodStats* Find(const std::vector<MethodStats>& group, const std::string& method);
const MethodStats* BestRdf(const std::vector<MethodStats>& group);

// a − b seed by seed, over the seeds both have: `quantity` is &MethodStats::J_avg, say.
// Pairs by seed_index, never by position, so rows in any order give the same difference.
Stat PairedDifference(const MethodStats& a, const MethodStats& b, Stat MethodStats::*quantity);

// δ(λ) = mean J_train(DF) − mean J_train(RDF λ) for each λ of a group (paper Fig 6).
struct DeltaPoint {
  double lambda, delta, delta_stderror, J_avg;
};
std::vector<DeltaPoint> DeltaCurve(const std::vector<MethodStats>& group);

}  // namespace rdfl
