#include "experiments/sweep/row_schema.h"

#include "core/error.h"

namespace rdfl {

namespace {

bool IsKey(const nlohmann::json& v) {
  if (!v.is_string()) return false;
  const std::string s = v.get<std::string>();
  if (s.size() != 16) return false;
  for (char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

bool IsPreference(const nlohmann::json& v) {
  if (v.is_number()) return true;
  if (!v.is_array() || v.empty()) return false;
  for (const auto& x : v)
    if (!x.is_number()) return false;
  return true;
}

bool IsNumberList(const nlohmann::json& v) {
  if (!v.is_array()) return false;
  for (const auto& x : v)
    if (!x.is_number()) return false;
  return true;
}

bool IsStringList(const nlohmann::json& v) {
  if (!v.is_array()) return false;
  for (const auto& x : v)
    if (!x.is_string()) return false;
  return true;
}

bool IsIndex(const nlohmann::json& v) { return v.is_number_integer() && v.get<long long>() >= 0; }

struct Checker {
  const nlohmann::json& row;
  const std::string& where;
  const nlohmann::json& Need(const char* field, bool (*ok)(const nlohmann::json&), const char* what) const {
    if (!row.contains(field))
      throw InputError(
          Cat(where, ": field '", field, "' is missing (not a row of an rdfl sweep, or an edited file)"));
    if (!ok(row[field]))
      throw InputError(Cat(where, ": field '", field, "' must be ", what, " (got ", Quote(row[field]), ")"));
    return row[field];
  }
  static std::string Quote(const nlohmann::json& v) {
    const std::string s = v.dump();
    return s.size() <= 60 ? s : s.substr(0, 57) + "...";
  }
};

}  // namespace

void ValidateSweepRow(const nlohmann::json& row, const std::string& where) {
  if (!row.is_object())
    throw InputError(Cat(where, ": a row must be a JSON object (got ", Checker::Quote(row), ")"));
  const Checker c{row, where};
  int schema = 1;
  if (row.contains("schema")) {
    schema = c.Need("schema", IsIndex, "an integer >= 1").get<int>();
    if (schema < 1 || schema > kSweepRowSchema)
      throw InputError(Cat(where, ": field 'schema' is ", schema,
                           "; this rdfl reads sweep rows of schema 1 to ", kSweepRowSchema,
                           schema > kSweepRowSchema
                               ? " (the rows were written by a newer rdfl: read them with that version)"
                               : ""));
  }
  c.Need("key", IsKey, "16 hexadecimal digits");
  c.Need("index", IsIndex, "an integer >= 0");
  const std::string method =
      c.Need(
           "method",
           [](const nlohmann::json& v) {
             return v.is_string() && (v == "mle" || v == "df" || v == "rdf" || v == "true");
           },
           "one of mle, df, rdf, true")
          .get<std::string>();
  if (method == "rdf")
    c.Need(
        "lambda", [](const nlohmann::json& v) { return v.is_number(); }, "a number for rdf");
  c.Need(
      "pw", [](const nlohmann::json& v) { return v.is_string(); }, "a P(w) spec string");
  c.Need("w_train", IsPreference, "a number or a list of numbers");
  c.Need("seed_index", IsIndex, "an integer >= 0");
  // Optional fields that results.csv (flat_row.cc) and the reports read: checked when
  // present, so a hand-written row cannot reach them as the wrong kind (was exit 4).
  if (row.contains("domain_options")) c.Need("domain_options", IsStringList, "a list of KEY=VALUE strings");
  if (row.contains("regions") && !row["regions"].is_null())
    c.Need(
        "regions",
        [](const nlohmann::json& v) {
          if (!v.is_array()) return false;
          for (const auto& r : v)
            if (!r.is_object() || !r.contains("pw") || !r["pw"].is_string() || !r.contains("J_avg") ||
                !r["J_avg"].is_number())
              return false;
          return true;
        },
        "a list of {\"pw\": spec, \"J_avg\": number}");
  if (row.contains("basis_names") && !row["basis_names"].is_null())
    c.Need("basis_names", IsStringList, "a list of strings (the reward bases' names)");
  if (row.contains("axes") && !row["axes"].is_null())
    c.Need(
        "axes", [](const nlohmann::json& v) { return v.is_object(); }, "an object of axis values");
  for (const char* f : {"J_train", "J_avg"})
    c.Need(
        f, [](const nlohmann::json& v) { return v.is_number(); }, "a number");
  c.Need(
      "per_w",
      [](const nlohmann::json& v) {
        if (!v.is_array()) return false;
        for (const auto& p : v)
          if (!p.is_object() || !p.contains("w") || !IsPreference(p["w"]) || !p.contains("J") ||
              !p["J"].is_number())
            return false;
        return true;
      },
      "a list of {\"w\": preference, \"J\": number}");
  if (schema < 2) return;
  for (const char* f : {"history", "restart_objectives"}) c.Need(f, IsNumberList, "a list of numbers");
  c.Need(
      "EUM", [](const nlohmann::json& v) { return v.is_number(); }, "a number");
  c.Need(
      "per_w",
      [](const nlohmann::json& v) {
        for (const auto& p : v)
          if (!p.contains("V") || !IsNumberList(p["V"]) || p["V"].empty()) return false;
        return true;
      },
      "a list of {\"w\", \"J\", \"V\": per-basis returns} in schema 2");
}

}  // namespace rdfl
