#pragma once
// A sweep: the Cartesian product of methods × w_train × P(w) × λ (RDF only) × seeds,
// every other setting shared; with axes (`--axis NAME=VALUES`, several `--domain`s), that
// product once per combination of axis values (a "variant"). Each cell is keyed by a hash
// of its resolved settings, so a resumed sweep recognises finished cells whatever order
// they finished in.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/method/training.h"
#include "experiments/sweep/cell_key.h"

namespace rdfl {

struct SweepCell;

// One axis beyond the five shorthands: a train flag ("tau"), a domain option
// ("domain.size") or "domain", with its values as the flag takes them.
struct SweepAxis {
  std::string name;
  std::vector<std::string> values;
};

struct SweepDefinition {
  std::string domain;
  std::vector<std::string> domain_options;
  std::vector<Method> methods;
  std::vector<double> lambdas;  // RDF cells only
  std::vector<PwOptions> pws;   // evaluation (and RDF training) distributions
  std::vector<Preference> w_trains;
  std::vector<PwOptions> eval_pws;  // extra regions every cell's model is evaluated on
  int seeds = 1;                    // seed indices first_seed … first_seed+seeds−1
  // 0 for every sweep but a second, disjoint seed set of the same definition (reproduce's
  // seed sets): the manifest and keys name it only when it is not 0, so the keys of sweeps
  // without it are what they were.
  int first_seed = 0;
  std::uint64_t root_seed = 0;  // cell seeds are DeriveSeed(root_seed, seed index)
  TrainSettings base;           // everything else (Adam, planner, τ, policy, …)
  // What the cells read besides the settings, by content (DomainInputs in
  // input_fingerprint.h): the files a domain option names, the plugin the domain comes
  // from. Part of every key and of the manifest; null for built-in domains without files.
  nlohmann::json inputs;

  // With axes: the sweep is the cells of `variants` in order, one definition per
  // combination of axis values (the last axis varies fastest), each naming its values in
  // `axis_values` ({"tau": "0.1", "domain.size": "12"}); the fields above are then unused.
  // Without axes `variants` is empty and the keys and manifest are those of a sweep
  // without the feature.
  std::vector<SweepAxis> axes;
  std::vector<SweepDefinition> variants;
  nlohmann::json axis_values;  // of a variant; null for a sweep without axes

  // The definition that holds a cell's domain, options and regions.
  const SweepDefinition& VariantOf(const SweepCell& cell) const;
  // "domain=toy,tau=0.1": a variant's axis values as a label ("" without axes).
  std::string VariantLabel() const;

  nlohmann::json ToJson() const;  // the manifest's "definition"
  // Throws InputError naming the flag: an empty axis, a bad value, or an axis value
  // given twice (the same λ, method, P(w) — also spelled differently — or w_train).
  void Validate() const;
};

struct SweepCell {
  int index = 0;    // position in the canonical enumeration
  int variant = 0;  // index into SweepDefinition::variants (0 without axes)
  Method method = Method::kDf;
  double lambda = 0.0;
  int pw_index = 0;
  int w_train_index = 0;
  int seed_index = 0;
  std::uint64_t seed = 0;
  TrainSettings settings;   // fully resolved
  nlohmann::json resolved;  // the settings that identify the cell
  std::string key;          // 16 hex digits of a 64-bit FNV-1a hash of `resolved`
};

// The most cells a sweep may have, and the most axis combinations: counted before the
// cells (or the combinations' definitions) are built, so that a typo such as `--seeds
// 1000000` or two 10 000-value ranges is one line at once instead of minutes of
// enumeration and gigabytes of cells.
constexpr long long kMaxSweepCells = 200000;
constexpr long long kMaxAxisCombinations = 10000;

// The number of cells `definition` enumerates (no domain is built), in 64 bits.
long long CellCount(const SweepDefinition& definition);
// InputError if CellCount(definition) > kMaxSweepCells, saying how many there would be.
void CheckCellCount(const SweepDefinition& definition);

// Cells in canonical order: variant (outermost), method, w_train, P(w), λ, seed (innermost).
std::vector<SweepCell> EnumerateCells(const SweepDefinition& definition);

// The number of cells of a manifest's definition (its JSON, as ToJson writes it), without
// the domains (DefinitionCells, definition_cells.h; InputError for a definition it cannot read).
int CountCells(const nlohmann::json& definition);

// The fields whose values differ between two manifests' definitions, "key: a -> b"; a
// list that differs is shown whole ("domain_options: [] -> [\"spacing=0.25\"]").
std::vector<std::string> DefinitionDifferences(const nlohmann::json& before, const nlohmann::json& after);

// Domain options in a canonical order (sorted by key; spaces around '=' removed), so
// that the order they were given in does not change a cell's key.
std::vector<std::string> CanonicalDomainOptions(const std::vector<std::string>& options);

}  // namespace rdfl
