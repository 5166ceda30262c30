// Reading a batch file (`hydrofit batch BATCH.yaml`, docs/batch.md) on the
// line-tracked YAML tree and its typed reads (yaml_tree.h, yaml_read.h).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "hydrofit/batch.h"
#include "hydrofit/errors.h"
#include "io/json.h"
#include "io/text_util.h"
#include "io/yaml_read.h"
#include "io/yaml_tree.h"

namespace hydrofit {
namespace {

using io_internal::Bound;
using io_internal::Describe;
using io_internal::Fail;
using io_internal::Index;
using io_internal::MapReader;
using io_internal::Quantity;
using io_internal::ReadList;
using io_internal::ReadNumber;
using io_internal::ReadString;
using Kind = io_internal::YamlNode::Kind;
namespace fs = std::filesystem;

// More runs than this is a mistake more often than a plan (a range with a
// tiny step); a larger study is several batches.
constexpr size_t kMaxRuns = 100000;
// Varied keys (the table's columns and vary's keys together): a case has a
// few hundred keys at most, so more is a wrong file (and a wide table's
// checks grow with the square of its columns).
constexpr size_t kMaxKeys = 1000;
// Values a batch holds (vary's lists, ranges expanded, and the runs times
// their keys, as BatchRuns lays them out): the memory of the plan, about
// 64 MB at this bound, far above a real study (10,000 sea states of 5
// keys: 50,000).
constexpr double kMaxValues = 2e6;

const std::vector<std::string>& StatisticKinds() {
  static const std::vector<std::string> kinds = {"mean", "std", "min", "max"};
  return kinds;
}

// Of a fit batch: a parameter's, or the fit's own (fit.cost, fit.iterations).
const std::vector<std::string>& FitStatisticKinds() {
  static const std::vector<std::string> kinds = {"value", "std_error"};
  return kinds;
}

// The values of one varied key: a list of scalars, or {from, to, step} or
// {from, to, count}.
std::vector<std::string> ReadValues(const io_internal::YamlNode& n,
                                    const std::string& path) {
  std::vector<std::string> values;
  if (n.kind == Kind::kList) {
    const auto& items = ReadList(n, path, "values (numbers or words)", 1);
    for (size_t i = 0; i < items.size(); ++i) {
      values.push_back(ReadString(*items[i], Index(path, i),
                                  "a value (a number or a word)"));
    }
    return values;
  }
  if (n.kind != Kind::kMap) {
    Fail(n, path,
         "wrong type; got " + Describe(n) +
             ", expected a list of values or a range {from, to, step} or "
             "{from, to, count}");
  }
  MapReader m(n, path, {"from", "to", "step", "count"});
  const double from = m.NeedNumber("from", {"the first value", ""});
  const double to = m.NeedNumber("to", {"the last value", ""});
  if (!(to >= from)) {
    m.FailAtKey("to", "must not be below from; got " + Describe(*m.Find("to")) +
                          ", expected a last value >= " +
                          json::NumberText(from));
  }
  if (m.Has("step") == m.Has("count")) {
    Fail(n, path,
         "give exactly one of step or count; got " + Describe(n) +
             ", expected {from, to, step} or {from, to, count}");
  }
  double count = 0.0;
  double step = 0.0;
  if (m.Has("step")) {
    step = m.NeedNumber("step", {"a step", "", Bound::kPositive});
    count = std::floor((to - from) / step + 1e-9) + 1.0;
  } else {
    count = static_cast<double>(io_internal::ReadInteger(
        *m.Find("count"), m.Sub("count"), "a number of values", 1,
        static_cast<long long>(kMaxRuns)));
    step = count > 1.0 ? (to - from) / (count - 1.0) : 0.0;
  }
  if (!(count <= static_cast<double>(kMaxRuns))) {
    Fail(n, path,
         "gives " + json::NumberText(count) + " values; expected at most " +
             std::to_string(kMaxRuns) + " (a larger step)");
  }
  for (int i = 0; i < static_cast<int>(count); ++i) {
    values.push_back(json::NumberText(from + i * step));
  }
  return values;
}

// One line of a CSV table split into its cells: commas separate them, a
// cell in double quotes may hold commas ("[1, 2]") and "" for a quote;
// spaces around a cell are dropped. False (with *error) for a quote that
// does not close.
bool SplitCsvLine(const std::string& line, std::vector<std::string>* cells,
                  std::string* error) {
  cells->clear();
  size_t i = 0;
  const size_t n = line.size();
  while (true) {
    while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::string cell;
    if (i < n && line[i] == '"') {
      ++i;
      bool closed = false;
      while (i < n) {
        if (line[i] == '"') {
          if (i + 1 < n && line[i + 1] == '"') {
            cell += '"';
            i += 2;
            continue;
          }
          ++i;
          closed = true;
          break;
        }
        cell += line[i++];
      }
      if (!closed) {
        *error = "a quoted cell does not close";
        return false;
      }
      while (i < n && (line[i] == ' ' || line[i] == '\t')) ++i;
      if (i < n && line[i] != ',') {
        *error = "text after a quoted cell; expected a comma";
        return false;
      }
    } else {
      while (i < n && line[i] != ',') cell += line[i++];
      while (!cell.empty() && (cell.back() == ' ' || cell.back() == '\t' ||
                               cell.back() == '\r')) {
        cell.pop_back();
      }
    }
    cells->push_back(cell);
    if (i >= n) return true;
    ++i;  // the comma
  }
}

// The table of runs: a header of key paths, a row of values per run; blank
// lines and lines starting with # are skipped. Messages name the file, the
// line and the column's key.
void ReadTable(const std::string& file, const std::vector<BatchVariation>& vary,
               BatchConfig* c) {
  std::string text, error;
  if (!io_internal::ReadTextFile(file, &text, &error)) {
    throw InputError(c->source + ": table: cannot open '" + file +
                     "': " + error);
  }
  std::vector<std::string> cells;
  int line_no = 0;
  size_t at = 0;
  bool header = true;
  while (at <= text.size()) {
    const size_t end = std::min(text.find('\n', at), text.size());
    std::string line = text.substr(at, end - at);
    at = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const size_t first = line.find_first_not_of(" \t");
    if (first == std::string::npos || line[first] == '#') {
      if (end == text.size()) break;
      continue;
    }
    if (!SplitCsvLine(line, &cells, &error)) {
      Fail(file, line_no, "",
           error + "; got '" + io_internal::Truncate(line, 80) + "'");
    }
    if (header) {
      if (cells.size() + vary.size() > kMaxKeys) {
        Fail(file, line_no, "",
             "the header has " + std::to_string(cells.size()) +
                 " columns" +
                 (vary.empty() ? ""
                               : " beside vary's " +
                                     std::to_string(vary.size()) + " keys") +
                 "; expected at most " + std::to_string(kMaxKeys) +
                 " varied keys");
      }
      for (size_t k = 0; k < cells.size(); ++k) {
        const std::string& key = cells[k];
        if (key.empty()) {
          Fail(file, line_no, "",
               "column " + std::to_string(k + 1) +
                   " of the header is empty; expected a key path "
                   "(waves.hs) per column");
        }
        if (io_internal::Contains(c->table_keys, key)) {
          Fail(file, line_no, "",
               "the key '" + key + "' heads two columns; expected each "
               "key once");
        }
        for (const BatchVariation& v : vary) {
          if (v.key == key) {
            Fail(file, line_no, "",
                 "the key '" + key + "' is a column here and in vary of " +
                     c->source + "; expected it in one of them");
          }
        }
        c->table_keys.push_back(key);
      }
      header = false;
    } else {
      if (cells.size() != c->table_keys.size()) {
        Fail(file, line_no, "",
             "the row has " + std::to_string(cells.size()) + " cell" +
                 (cells.size() == 1 ? "" : "s") + "; expected " +
                 std::to_string(c->table_keys.size()) + ", one per key of "
                 "the header (" +
                 io_internal::Truncate(io_internal::Join(c->table_keys), 120) +
                 ")");
      }
      for (size_t k = 0; k < cells.size(); ++k) {
        if (cells[k].empty()) {
          Fail(file, line_no, c->table_keys[k],
               "the cell is empty; expected a value");
        }
      }
      c->table_rows.push_back(cells);
      if (c->table_rows.size() > kMaxRuns) {
        Fail(file, line_no, "",
             "more than " + std::to_string(kMaxRuns) +
                 " rows; expected at most that many runs");
      }
    }
    if (end == text.size()) break;
  }
  if (header) {
    Fail(file, 0, "", "no header; expected a line of key paths (waves.hs, "
                      "waves.tp) and a row of values per run");
  }
  if (c->table_rows.empty()) {
    Fail(file, 0, "", "no rows under the header; expected a row per run");
  }
}

}  // namespace

BatchConfig ReadBatchConfig(const std::string& path) {
  std::string text, error;
  if (!io_internal::ReadTextFile(path, &text, &error)) {
    throw InputError("cannot open batch file '" + path + "': " + error);
  }
  const io_internal::YamlFileKind kind{
      "batch",
      "name, case, fit, vary, table, combine, statistics, "
      "timeseries_channels, statistics_from",
      "a name such as 'vary'"};
  const io_internal::YamlNodePtr root =
      io_internal::LoadYamlTree(text, path, kind);
  MapReader m(*root, "",
              {"name", "case", "fit", "vary", "table", "combine",
               "statistics", "timeseries_channels", "statistics_from"});
  BatchConfig c;
  c.source = path;
  c.name = fs::path(path).stem().string();
  m.String("name", "a batch name", false, &c.name);
  // a case, or a fit file: one of them
  const io_internal::YamlNode* fit = m.Find("fit");
  if (fit != nullptr && m.Find("case") != nullptr) {
    m.FailAtKey("fit", "a batch runs a case or a fit file; got both case and "
                       "fit, expected one of them");
  }
  const std::string file =
      fit != nullptr
          ? ReadString(*fit, "fit", "the path of a fit file")
          : ReadString(m.NeedExpecting("case",
                                       "the path of the case file run (or "
                                       "fit: a fit file)"),
                       "case", "the path of a case file");
  std::string resolved =
      (fs::path(path).parent_path() / file).lexically_normal().string();
  if (resolved.empty()) resolved = file;
  (fit != nullptr ? c.fit_file : c.case_file) = resolved;
  const bool fit_batch = fit != nullptr;

  const io_internal::YamlNode* table = m.Find("table");
  const io_internal::YamlNode* vary =
      table != nullptr
          ? m.Find("vary")
          : &m.NeedExpecting("vary",
                             "a map of key paths to their values (waves.seed: "
                             "[1, 2, 3]), or a table of runs (table: "
                             "runs.csv)");
  if (vary != nullptr) {
    if (vary->kind != Kind::kMap || vary->entries.empty()) {
      Fail(*vary, "vary",
           "wrong type; got " + Describe(*vary) +
               ", expected a map of key paths to their values (waves.seed: "
               "[1, 2, 3])");
    }
    if (vary->entries.size() > kMaxKeys) {
      Fail(*vary, "vary",
           "has " + std::to_string(vary->entries.size()) +
               " keys; expected at most " + std::to_string(kMaxKeys) +
               " varied keys");
    }
    double values = 0.0;
    for (const io_internal::YamlEntry& e : vary->entries) {
      const std::string key = io_internal::Child("vary", e.key);
      c.vary.push_back({e.key, ReadValues(*e.value, key)});
      values += static_cast<double>(c.vary.back().values.size());
      if (values > kMaxValues) {
        Fail(*e.value, key,
             "vary's lists reach " + json::NumberText(values) +
                 " values here; expected at most " +
                 json::NumberText(kMaxValues) + " in all (fewer or coarser "
                 "ranges, or several batches)");
      }
    }
  }
  if (table != nullptr) {
    const std::string file =
        ReadString(*table, "table", "the path of a CSV file of runs");
    c.table_file =
        (fs::path(path).parent_path() / file).lexically_normal().string();
    if (c.table_file.empty()) c.table_file = file;
    ReadTable(c.table_file, c.vary, &c);
  }
  if (const io_internal::YamlNode* v = m.Find("combine")) {
    const std::string combine =
        ReadString(*v, "combine", "product or zip");
    if (combine != "product" && combine != "zip") {
      Fail(*v, "combine",
           "unknown combination; got " + Describe(*v) +
               ", expected product or zip");
    }
    c.zip = combine == "zip";
  }
  if (c.zip) {
    for (const BatchVariation& v : c.vary) {
      if (v.values.size() != c.vary.front().values.size()) {
        m.FailAtKey("vary",
                    "combine zip needs lists of one length; got " +
                        std::to_string(c.vary.front().values.size()) +
                        " values of " + c.vary.front().key + " and " +
                        std::to_string(v.values.size()) + " of " + v.key +
                        ", expected the same number for every key");
      }
    }
  }
  double runs = c.table_rows.empty() ? 1.0 : c.table_rows.size();
  if (c.zip && !c.vary.empty()) {
    runs *= c.vary.front().values.size();
  } else if (!c.zip) {
    for (const BatchVariation& v : c.vary) runs *= v.values.size();
  }
  const double keys =
      static_cast<double>(c.table_keys.size() + c.vary.size());
  if (runs <= static_cast<double>(kMaxRuns) && runs * keys > kMaxValues) {
    m.FailAtKey(c.vary.empty() ? "table" : "vary",
                "gives " + json::NumberText(runs) + " runs of " +
                    json::NumberText(keys) + " varied keys, " +
                    json::NumberText(runs * keys) + " values; expected at "
                    "most " + json::NumberText(kMaxValues) +
                    " (fewer runs or keys, or several batches)");
  }
  if (runs > static_cast<double>(kMaxRuns)) {
    m.FailAtKey(c.vary.empty() ? "table" : "vary",
                "gives " + json::NumberText(runs) + " runs (" +
                    (c.table_rows.empty() ? "" : "the table's rows times ") +
                    (c.zip ? "the lists' length" : "the product of the lists") +
                    "); expected at most " + std::to_string(kMaxRuns));
  }

  const auto& stats = ReadList(
      m.NeedExpecting("statistics",
                      "a list of channel.statistic (surge.std, "
                      "tendon_t1_tension.max)"),
      "statistics", "channel.statistic (mean, std, min or max)", 1);
  for (size_t i = 0; i < stats.size(); ++i) {
    const std::string p = Index("statistics", i);
    const std::string s =
        ReadString(*stats[i], p, "channel.statistic (surge.std)");
    const size_t dot = s.rfind('.');
    const std::string stat = dot == std::string::npos ? "" : s.substr(dot + 1);
    if (fit_batch) {
      const bool own = s == "fit.cost" || s == "fit.iterations";
      if (!own && (dot == std::string::npos || dot == 0 ||
                   !io_internal::Contains(FitStatisticKinds(), stat))) {
        Fail(*stats[i], p,
             "not a statistic of a fit; got " + Describe(*stats[i]) +
                 ", expected a parameter's name (as fit.json has it), '.', "
                 "and value or std_error (cd.columns.value), or fit.cost or "
                 "fit.iterations" +
                 io_internal::DidYouMean(stat, FitStatisticKinds()));
      }
      c.statistics.push_back(s);
      continue;
    }
    if (dot == std::string::npos || dot == 0 ||
        !io_internal::Contains(StatisticKinds(), stat)) {
      Fail(*stats[i], p,
           "not a channel.statistic; got " + Describe(*stats[i]) +
               ", expected a channel name, '.', and one of " +
               io_internal::Join(StatisticKinds()) +
               io_internal::DidYouMean(stat, StatisticKinds()));
    }
    c.statistics.push_back(s);
  }
  if (fit_batch) {
    for (const char* key : {"timeseries_channels", "statistics_from"}) {
      if (m.Find(key) != nullptr) {
        m.FailAtKey(key, std::string("not a key of a fit batch; got ") + key +
                             ", expected it only with case: (a fit's "
                             "statistics come from its fit.json)");
      }
    }
    return c;
  }
  if (const io_internal::YamlNode* v = m.Find("timeseries_channels")) {
    const auto& items = ReadList(*v, "timeseries_channels",
                                 "channel names or globs", 1);
    for (size_t i = 0; i < items.size(); ++i) {
      c.timeseries_channels.push_back(
          ReadString(*items[i], Index("timeseries_channels", i),
                     "a channel name or glob"));
    }
  } else {
    for (const std::string& s : c.statistics) {
      const std::string channel = s.substr(0, s.rfind('.'));
      if (!io_internal::Contains(c.timeseries_channels, channel)) {
        c.timeseries_channels.push_back(channel);
      }
    }
  }
  if (const io_internal::YamlNode* v = m.Find("statistics_from")) {
    if (v->kind == Kind::kScalar && v->text == "ramp") {
      c.statistics_from = -1.0;
    } else {
      c.statistics_from = ReadNumber(
          *v, "statistics_from",
          {"a time (or ramp: the case's ramp_time)", "s", Bound::kNonNegative});
    }
  }
  return c;
}

std::vector<std::string> BatchKeys(const BatchConfig& c) {
  std::vector<std::string> keys = c.table_keys;
  for (const BatchVariation& v : c.vary) keys.push_back(v.key);
  return keys;
}

namespace {

// vary's combinations alone
std::vector<std::vector<std::string>> VaryRuns(const BatchConfig& c) {
  std::vector<std::vector<std::string>> runs;
  if (c.vary.empty()) return {{}};
  if (c.zip) {
    for (size_t i = 0; i < c.vary.front().values.size(); ++i) {
      std::vector<std::string> run;
      for (const BatchVariation& v : c.vary) run.push_back(v.values[i]);
      runs.push_back(run);
    }
    return runs;
  }
  // product, the last key varying fastest
  std::vector<size_t> at(c.vary.size(), 0);
  while (true) {
    std::vector<std::string> run;
    for (size_t k = 0; k < c.vary.size(); ++k) {
      run.push_back(c.vary[k].values[at[k]]);
    }
    runs.push_back(run);
    size_t k = c.vary.size();
    while (k > 0) {
      --k;
      if (++at[k] < c.vary[k].values.size()) break;
      at[k] = 0;
      if (k == 0) return runs;
    }
  }
}

}  // namespace

std::vector<std::vector<std::string>> BatchRuns(const BatchConfig& c) {
  const std::vector<std::vector<std::string>> combos = VaryRuns(c);
  if (c.table_rows.empty()) {
    return c.vary.empty() ? std::vector<std::vector<std::string>>{} : combos;
  }
  std::vector<std::vector<std::string>> runs;
  for (const std::vector<std::string>& row : c.table_rows) {
    for (const std::vector<std::string>& combo : combos) {
      std::vector<std::string> run = row;
      run.insert(run.end(), combo.begin(), combo.end());
      runs.push_back(run);
    }
  }
  return runs;
}

}  // namespace hydrofit
