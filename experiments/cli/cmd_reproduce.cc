#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <thread>

#include "core/error.h"
#include "core/parse.h"
#include "experiments/io/file_output.h"

#include "experiments/cli/commands.h"
#include "experiments/reproduce/reproduce.h"

namespace rdfl::cli {

namespace {

// `dir` (created with its parents) accepts a new file: checked before the first sweep, so
// that a folder that cannot be written fails at once, not after hours of training.
void CheckWritableFolder(const std::string& dir, const std::string& flag) {
  CreateFolders(dir, flag);
  const std::string probe = Cat(dir, "/.rdfl_write_check.", ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(Cat(flag, ": cannot write in '", dir, "': ", std::strerror(errno)));
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

int RunReproduce(const std::vector<std::string>& args) {
  po::options_description desc(
      "rdfl reproduce: the paper's tables and figures into docs/results.md, docs/results.json, "
      "docs/figures/");
  ReproduceOptions o;
  std::string seeds = "10", figure_seeds = "3", jobs, only;
  desc.add_options()(
      "what", po::value(&o.what)->default_value(o.what),
      "table1 | table2 | table3 | table3-classes | table4 | figures | map | all (also positional)")(
      "seeds", po::value(&seeds)->default_value(seeds), "seeds per table cell")(
      "figure-seeds", po::value(&figure_seeds)->default_value(figure_seeds),
      "seeds per sensitivity-figure cell")("jobs", po::value(&jobs),
                                           "cells in parallel (default: the number of cores)")(
      "only", po::value(&only),
      "comma-separated table settings to run (results.json \"tables\" ids: table1_0.25, table3_physics, …)")(
      "cache", po::value(&o.cache_dir)->default_value(o.cache_dir), "folder of the cached, resumable sweeps")(
      "docs", po::value(&o.docs_dir)->default_value(o.docs_dir),
      "where results.md, results.json and figures/ go");
  po::positional_options_description pos;
  pos.add("what", 1);
  po::variables_map vm;
  if (!Parse("reproduce", "table1|table2|table3|table3-classes|table4|figures|map|all [--seeds 10]", desc,
             args, &vm, &pos))
    return 0;
  o.seeds = ParsePositiveInt(seeds, "--seeds", 1, 10000);
  if (vm.count("only"))
    for (const auto& id : Split(only, ',')) o.only.push_back(Trim(id));  // Validate refuses empty ids
  o.figure_seeds = ParsePositiveInt(figure_seeds, "--figure-seeds", 1, 10000);
  o.jobs = jobs.empty() ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))
                        : ParsePositiveInt(jobs, "--jobs", 1, 4096);
  o.Validate();
  CheckOnlyIds(o);  // before any folder is made
  CheckWritableFolder(o.docs_dir, "--docs");
  CheckWritableFolder(o.cache_dir, "--cache");
  return Reproduce(o);
}

}  // namespace rdfl::cli
