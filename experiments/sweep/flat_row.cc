#include "experiments/sweep/flat_row.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace rdfl {

namespace {

// The cell, its swept settings and its headline numbers, in this order; then the domain's
// options and the regions (inserted after "domain" and "J_avg"), then the rest by name.
const std::vector<std::string>& LeadingColumns() {
  static const std::vector<std::string> columns = {
      "key",       "index",     "schema",          "domain",     "method",       "lambda",    "pw",
      "pw_points", "pw_rule",   "w_train",         "seed_index", "seed",         "J_train",   "J_avg",
      "EUM",       "objective", "start_objective", "improved",   "wall_seconds", "git_commit"};
  return columns;
}

// A list of numbers that is a preference (w_train for K > 2): one text field "a/b/c".
bool IsNumberList(const nlohmann::json& v) {
  if (!v.is_array() || v.empty()) return false;
  return std::all_of(v.begin(), v.end(), [](const nlohmann::json& x) { return x.is_number(); });
}

// "1/0/0" rather than "1.0/0.0/0.0": the spelling --w-train takes.
std::string PreferenceText(const nlohmann::json& v) {
  std::string text;
  for (const auto& x : v) {
    const double d = x.get<double>();
    const bool whole = d == std::floor(d) && std::abs(d) < 1e15;
    text += (text.empty() ? "" : "/") + (whole ? std::to_string(static_cast<long long>(d)) : x.dump());
  }
  return text;
}

void FlattenObject(const nlohmann::json& object, const std::string& prefix,
                   std::map<std::string, nlohmann::json>* out) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    const std::string name = prefix + it.key();
    if (it->is_object())
      FlattenObject(*it, name + ".", out);
    else if (!it->is_array())
      (*out)[name] = *it;  // lists stay in the JSONL
  }
}

std::string CsvEscape(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string Field(const nlohmann::json& v) {
  if (v.is_string()) return CsvEscape(v.get<std::string>());
  if (v.is_null()) return "";
  return CsvEscape(v.dump());
}

}  // namespace

FlatRow FlattenRow(const nlohmann::json& row) {
  FlatRow out;
  std::set<std::string> used;
  const auto add = [&](const std::string& column, const nlohmann::json& value) {
    if (used.insert(column).second) out.emplace_back(column, value);
  };
  for (const auto& column : LeadingColumns()) {
    if (!row.contains(column)) continue;
    const nlohmann::json& v = row[column];
    if (column == "w_train" && IsNumberList(v))
      add(column, PreferenceText(v));
    else if (!v.is_array() && !v.is_object())
      add(column, v);
    if (column == "domain" && row.contains("domain_options"))
      for (const auto& kv : row["domain_options"]) {
        const std::string text = kv.get<std::string>();
        const auto eq = text.find('=');
        add("domain." + text.substr(0, eq),
            eq == std::string::npos ? nlohmann::json(true) : nlohmann::json(text.substr(eq + 1)));
      }
    if (column == "J_avg" && row.contains("regions"))
      for (const auto& region : row["regions"])
        add("J_avg[" + region.at("pw").get<std::string>() + "]", region.at("J_avg"));
  }
  std::map<std::string, nlohmann::json> rest;
  nlohmann::json others = nlohmann::json::object();
  // Fields that hold lists, also where a row has null instead (θ of the True method).
  static const std::set<std::string> lists = {"domain_options",     "regions", "theta", "per_w", "history",
                                              "restart_objectives", "eval_pws"};
  for (auto it = row.begin(); it != row.end(); ++it)
    if (!used.count(it.key()) && !lists.count(it.key())) others[it.key()] = *it;
  FlattenObject(others, "", &rest);
  for (const auto& [column, value] : rest) add(column, value);
  return out;
}

std::vector<std::string> FlatColumns(const std::vector<nlohmann::json>& rows) {
  std::vector<std::string> columns;
  std::set<std::string> seen;
  for (const auto& row : rows)
    for (const auto& [column, value] : FlattenRow(row))
      if (seen.insert(column).second) columns.push_back(column);
  return columns;
}

std::string CsvHeaderLine(const std::vector<std::string>& columns) {
  std::string line;
  for (std::size_t i = 0; i < columns.size(); ++i) line += (i ? "," : "") + CsvEscape(columns[i]);
  return line + "\n";
}

std::string CsvRowLine(const nlohmann::json& row, const std::vector<std::string>& columns) {
  std::map<std::string, nlohmann::json> values;
  for (auto& [column, value] : FlattenRow(row)) values[column] = value;
  std::string line;
  for (std::size_t i = 0; i < columns.size(); ++i) {
    const auto it = values.find(columns[i]);
    line += (i ? "," : "") + (it == values.end() ? std::string() : Field(it->second));
  }
  return line + "\n";
}

std::vector<std::string> ParseCsvHeader(const std::string& line) {
  std::vector<std::string> columns;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
        field += '"', ++i;
      else if (c == '"')
        quoted = false;
      else
        field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      columns.push_back(field);
      field.clear();
    } else if (c != '\n' && c != '\r') {
      field += c;
    }
  }
  columns.push_back(field);
  return columns;
}

}  // namespace rdfl
