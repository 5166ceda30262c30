// Reading a batch file (`hydrofit batch BATCH.yaml`, docs/batch.md) on the
// line-tracked YAML tree and its typed reads (yaml_tree.h, yaml_read.h).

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

const std::vector<std::string>& StatisticKinds() {
  static const std::vector<std::string> kinds = {"mean", "std", "min", "max"};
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

}  // namespace

BatchConfig ReadBatchConfig(const std::string& path) {
  std::string text, error;
  if (!io_internal::ReadTextFile(path, &text, &error)) {
    throw InputError("cannot open batch file '" + path + "': " + error);
  }
  const io_internal::YamlFileKind kind{
      "batch",
      "name, case, vary, combine, statistics, timeseries_channels, "
      "statistics_from",
      "a name such as 'vary'"};
  const io_internal::YamlNodePtr root =
      io_internal::LoadYamlTree(text, path, kind);
  MapReader m(*root, "",
              {"name", "case", "vary", "combine", "statistics",
               "timeseries_channels", "statistics_from"});
  BatchConfig c;
  c.source = path;
  c.name = fs::path(path).stem().string();
  m.String("name", "a batch name", false, &c.name);
  const std::string case_file =
      ReadString(m.NeedExpecting("case", "the path of the case file run"),
                 "case", "the path of a case file");
  c.case_file = (fs::path(path).parent_path() / case_file).lexically_normal()
                    .string();
  if (c.case_file.empty()) c.case_file = case_file;

  const io_internal::YamlNode& vary = m.NeedExpecting(
      "vary", "a map of key paths to their values (waves.seed: [1, 2, 3])");
  if (vary.kind != Kind::kMap || vary.entries.empty()) {
    Fail(vary, "vary",
         "wrong type; got " + Describe(vary) +
             ", expected a map of key paths to their values (waves.seed: "
             "[1, 2, 3])");
  }
  for (const io_internal::YamlEntry& e : vary.entries) {
    c.vary.push_back(
        {e.key, ReadValues(*e.value, io_internal::Child("vary", e.key))});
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
  } else {
    double runs = 1.0;
    for (const BatchVariation& v : c.vary) runs *= v.values.size();
    if (runs > static_cast<double>(kMaxRuns)) {
      m.FailAtKey("vary", "gives " + json::NumberText(runs) +
                              " runs (the product of the lists); expected "
                              "at most " +
                              std::to_string(kMaxRuns));
    }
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

std::vector<std::vector<std::string>> BatchRuns(const BatchConfig& c) {
  std::vector<std::vector<std::string>> runs;
  if (c.vary.empty()) return runs;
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

}  // namespace hydrofit
