#pragma once
// `rdfl sweep --axis NAME=VALUES`: any flag of `rdfl train` or any domain option as a sweep
// axis (docs/sweeps.md, "Axes"). The sweepable flags are read from TrainFlags::Add, so a
// flag added to `rdfl train` is sweepable without an edit here, and each value is parsed
// and validated by that flag's own parser when the sweep resolves its variants.
#include <string>
#include <vector>

#include "experiments/api/train_settings.h"
#include "experiments/sweep/sweep_definition.h"

namespace rdfl::cli {

// The flags --axis takes, in --help order, then "domain.KEY". Left out: the shorthand axes
// (--lambda, --w-train, --pw, --methods, --seeds have their own flags), --domain (give
// several: --domain toy,chain), --domain-option (domain.KEY) and --threads (a cell's
// numbers do not depend on it).
std::vector<std::string> SweepableFlags();

// "NAME=V1,V2,…" or "NAME=LO:HI:N" (N evenly spaced numbers from LO to HI). InputError naming
// the axis: no '=', an empty value, a value given twice, or an unknown NAME (listing the
// sweepable flags). The shorthands lambda, w-train and methods are accepted and returned
// with their names (the caller moves them to their flags).
SweepAxis ParseAxis(const std::string& text);

// Sets one axis value in `flags` as if its flag had been given ("domain.size" replaces
// or adds the domain option size=VALUE). Only parses as the flag's store does; the value
// is validated when the flags are resolved.
void ApplyAxisValue(const std::string& name, const std::string& value, TrainFlags* flags);

}  // namespace rdfl::cli
