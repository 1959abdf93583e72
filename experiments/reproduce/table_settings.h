#pragma once
// The table settings of `rdfl reproduce`, one entry per table of docs/results.md, in the
// order they are written: each names the cached sweep it reads (name + definition: the
// cache folder), the target that writes it and its row of the evidence map. The tables
// and the map ("Where RDF helps") read the same entries, hence the same cache folders.
#include <string>
#include <vector>

#include "experiments/reproduce/replication.h"
#include "experiments/sweep/sweep_definition.h"

namespace rdfl {

struct Experiment {
  std::string name;  // cache folder stem
  SweepDefinition definition;
};

struct TableSetting {
  std::string target;               // the `reproduce` target that writes the table: table1, table2, …
  std::string section;              // the heading of that target's tables in results.md
  std::string id;                   // the key under results.json "tables"
  std::string table;                // the verdict line's table name and paper_numbers.h's
  std::string title, figure;        // the table's heading; the stem of its returns-vs-w figure
  std::string domain, model_class;  // the evidence map's row
  Experiment experiment;
  bool room_above_df = false;    // print True − DF under the table
  bool second_seed_set = false;  // also run seeds S…2S−1 (docs/reproducing.md, "Disjoint seed sets")
  Replication replication = Replication::kOptimiserAndSampling;
  bool map_only = false;  // a row of the evidence map only, no table (the benchmark domains)
};

// A sweep of `domain_name` with the domain's default settings for these options; the
// reproduce root seed (2023), seeds 0 … seeds−1.
SweepDefinition Definition(const std::string& domain_name, std::vector<Method> methods,
                           std::vector<double> lambdas, const std::string& w_train,
                           std::vector<std::string> pws, std::vector<std::string> eval_pws, int seeds,
                           int points = 0, std::vector<std::string> domain_options = {});

// The paper's tables and ours (issues 17, 21), then the benchmark domains' map rows
// (BenchmarkMapSettings), `seeds` seeds each; settings of a domain that is not registered
// are left out.
std::vector<TableSetting> PaperTableSettings(int seeds);

// The evidence map's rows of the benchmark domains (issue 32): deep-sea-treasure,
// resource-gathering, fruit-tree and four-room at their defaults (w_train, P(w), λ), DF,
// MLE, RDF and True over `seeds` problem instances (each seed draws the true dynamics from
// the domain's documented family). Map-only: `rdfl reproduce map` writes their rows.
std::vector<TableSetting> BenchmarkMapSettings(int seeds);

// The same experiment on the next `seeds` seed indices (S … 2S−1 for S seeds): disjoint
// from the first set's, in its own cache folder, pooled with it by seed index.
Experiment SecondSeedSet(const Experiment& first);

}  // namespace rdfl
