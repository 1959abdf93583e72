// libFuzzer harness: what `plot`, `select-lambda`, `merge` and `sweep --resume` read from a
// sweep folder. The first line of the input is manifest.json's "definition" (JSON), the
// other complete lines are results.jsonl. Each row goes through the row schema
// (row_schema.h) and the check against the definition's cells (definition_cells.h); the
// accepted rows are aggregated and tabulated as `plot` does. Bad input must throw
// InputError (a statistic that cannot be formed: NumericalError); any other exception
// (nlohmann's type_error was "internal error", exit 4), a crash or a broken invariant
// (more finished cells than the definition has, a group the rows do not make) is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "experiments/report/aggregate.h"
#include "experiments/report/metrics_table.h"
#include "experiments/sweep/definition_cells.h"
#include "experiments/sweep/row_schema.h"

namespace {

[[noreturn]] void Fail(const std::string& what) {
  std::fprintf(stderr, "fuzz_sweep_rows: %s\n", what.c_str());
  std::abort();
}

void Run(const std::string& text) {
  const auto first = text.find('\n');
  const nlohmann::json definition = nlohmann::json::parse(text.substr(0, first), nullptr, false);
  if (definition.is_discarded()) return;  // the reader refuses it as "not valid JSON"
  const auto cells = rdfl::DefinitionCells(definition, "manifest.json");
  std::vector<nlohmann::json> rows;
  std::set<std::string> keys;
  for (std::size_t start = first == std::string::npos ? text.size() : first + 1; start < text.size();) {
    const auto end = text.find('\n', start);
    if (end == std::string::npos) break;  // a torn last line is not a row
    const std::string where = "results.jsonl:" + std::to_string(rows.size() + 1);
    const nlohmann::json row = nlohmann::json::parse(text.substr(start, end - start), nullptr, false);
    if (row.is_discarded()) return;
    rdfl::ValidateSweepRow(row, where);
    rdfl::CheckRowAgainstCells(row, cells, where);
    if (!keys.insert(row.at("key").get<std::string>()).second) return;  // refused as "appears twice"
    rows.push_back(row);
    start = end + 1;
  }
  if (keys.size() > cells.size()) Fail("more finished cells than the definition has");
  if (rows.empty()) return;
  const auto groups = rdfl::Aggregate(rows);
  std::size_t members = 0;
  for (const auto& [key, methods] : groups)
    for (const auto& m : methods) members += m.J_avg.values.size();
  if (members != rows.size()) Fail("the groups do not hold every row once");
  rdfl::MetricsMarkdown(groups, rows);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    Run(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const rdfl::InputError& e) {
    if (std::string(e.what()).empty()) Fail("an empty InputError");
  } catch (const rdfl::NumericalError& e) {
    if (std::string(e.what()).empty()) Fail("an empty NumericalError");
  } catch (const std::exception& e) {
    Fail(std::string("an exception that is not InputError: ") + e.what());
  }
  return 0;
}
