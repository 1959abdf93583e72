#pragma once
// The sweep a command line defines: its definition resolved from the flags of `rdfl train`
// (with each domain's defaults), and with axes (`--axis`, several `--domain`) one resolved
// definition per combination of axis values, every value checked by its flag's own parser
// before anything runs (docs/sweeps.md, "Axes").
#include <string>
#include <vector>

#include "experiments/api/train_settings.h"
#include "experiments/sweep/sweep_definition.h"

namespace rdfl::cli {

// A sweep without axes (or one variant of a sweep with axes); `w_trains_text` (if set)
// receives the --w-train list as resolved (the domain's default when not given).
SweepDefinition ResolveSweepDefinition(const TrainFlags& flags, const std::string& methods,
                                       const std::string& seeds, const std::vector<std::string>& eval_pw,
                                       std::string* w_trains_text = nullptr);

// Fills d->variants from d->axes (InputError naming the axis value, or the combination, at
// fault).
void ResolveSweepVariants(const TrainFlags& flags, const std::string& methods, const std::string& seeds,
                          const std::vector<std::string>& eval_pw, SweepDefinition* d);

// The axes of the command line: several --domain (first), then every --axis. A shorthand
// axis (lambda, w-train, methods) is moved into its flag's list instead; an axis whose flag
// is given too is refused.
std::vector<SweepAxis> CommandLineAxes(const std::vector<std::string>& texts, const po::variables_map& vm,
                                       TrainFlags* flags, std::string* methods);

// manifest.ini of a sweep with axes: every flag as given, so that `--config DIR/manifest.ini
// --resume` resolves the same variants.
std::string AxesManifestIni(const po::variables_map& vm, const std::string& out);

}  // namespace rdfl::cli
