// The Python module `hydrofit` (pybind11, docs/python.md): the library's
// case reading, simulation and fit, with results as numpy arrays and Python
// objects. No physics here: every call goes to the same functions as the
// command line, so the numbers are the command line's.

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <csignal>
#include <optional>
#include <cmath>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "hydrofit/case_io.h"
#include "hydrofit/compare_job.h"
#include "hydrofit/decay_job.h"
#include "hydrofit/dynamics.h"
#include "hydrofit/errors.h"
#include "hydrofit/fit_config.h"
#include "hydrofit/fit_job.h"
#include "hydrofit/irf.h"
#include "hydrofit/model.h"
#include "hydrofit/output.h"
#include "hydrofit/overrides.h"
#include "hydrofit/parameters.h"
#include "hydrofit/sensitivity_job.h"
#include "hydrofit/simulate.h"
#include "hydrofit/spectrum_job.h"

namespace py = pybind11;

namespace hydrofit {
namespace {

// A case as Python holds it: where it came from (a file, or YAML text with
// the name that stands for its file) and the edits made since, applied as
// the command line's --set overrides, so that every edit is checked like a
// key of the file and its messages name it.
class PyCase {
 public:
  static PyCase FromFile(const std::string& path) {
    PyCase c;
    c.path_ = path;
    c.Read();
    return c;
  }
  static PyCase FromYaml(const std::string& text, const std::string& source) {
    PyCase c;
    c.text_ = text;
    c.from_text_ = true;
    c.path_ = source;
    c.Read();
    return c;
  }

  // KEY.PATH = VALUE (VALUE as YAML: numbers, words, [lists], {maps});
  // the case is read again, so a bad value raises here and leaves the case
  // as it was.
  void Set(const std::string& key, const std::string& value) {
    KeyOverride o;
    std::string error;
    if (!ParseKeyOverride(key + "=" + value, &o, &error)) {
      throw InputError("set: " + error);
    }
    o.text = key + "=" + value;
    std::vector<KeyOverride> before = overrides_;
    overrides_.push_back(o);
    try {
      Read();
    } catch (...) {
      overrides_ = before;
      throw;
    }
  }

  std::string ToYaml() const { return WriteCaseYaml(config_); }
  const CaseConfig& config() const { return config_; }
  const std::string& path() const { return path_; }
  bool from_text() const { return from_text_; }
  std::vector<std::string> Overrides() const {
    std::vector<std::string> texts;
    for (const KeyOverride& o : overrides_) texts.push_back(o.text);
    return texts;
  }

 private:
  void Read() {
    config_ = from_text_ ? ParseCase(text_, path_, overrides_)
                         : ReadCase(path_, overrides_);
  }

  std::string path_, text_;
  bool from_text_ = false;
  std::vector<KeyOverride> overrides_;
  CaseConfig config_;
};

// A Python value as the YAML text of an override: True/False as true/false,
// numbers as Python prints them (repr: all the digits), lists and dicts as
// flow collections, text as given.
std::string YamlText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) {
    return py::repr(v).cast<std::string>();
  }
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string s = "[";
    bool first = true;
    for (const py::handle& item : v) {
      s += (first ? "" : ", ") + YamlText(item);
      first = false;
    }
    return s + "]";
  }
  if (py::isinstance<py::dict>(v)) {
    std::string s = "{";
    bool first = true;
    for (const auto& kv : v.cast<py::dict>()) {
      s += (first ? "" : ", ") + py::str(kv.first).cast<std::string>() +
           ": " + YamlText(kv.second);
      first = false;
    }
    return s + "}";
  }
  if (v.is_none()) return "";
  // numpy scalars and the like: their float value
  return py::repr(py::float_(py::reinterpret_borrow<py::object>(v)))
      .cast<std::string>();
}

// Ctrl-C while C++ runs: Python's handler only marks the signal; this runs
// it (raising KeyboardInterrupt) and carries the exception out of the run.
void CheckSignals() {
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
}

py::dict SimulateCase(const PyCase& c, const std::vector<std::string>& channels,
                      const py::object& progress) {
  const Model model = BuildModel(c.config());
  Simulator<double> simulator(model, Parameters<double>::FromModel(model));
  const std::vector<Channel> all = TimeSeriesChannels(model);
  const std::vector<size_t> columns =
      SelectChannels(all, channels, "simulate: channels");
  std::vector<std::vector<double>> series(columns.size());
  std::vector<ChannelStats> stats(all.size());
  std::vector<double> values;
  const double duration = model.n_steps * model.time_step;
  simulator.Run(
      [&](const StepRecord<double>& record) {
        ChannelValues(model, record, &values);
        for (size_t i = 0; i < values.size(); ++i) stats[i].Add(values[i]);
        for (size_t k = 0; k < columns.size(); ++k) {
          series[k].push_back(values[columns[k]]);
        }
      },
      [&](double t) {
        CheckSignals();
        if (!progress.is_none()) progress(t, duration);
      },
      20);
  py::dict arrays, units, summary;
  for (size_t k = 0; k < columns.size(); ++k) {
    const Channel& ch = all[columns[k]];
    py::array_t<double> a(series[k].size());
    std::copy(series[k].begin(), series[k].end(), a.mutable_data());
    arrays[py::str(ch.name)] = a;
    units[py::str(ch.name)] = ch.unit;
  }
  for (size_t i = 0; i < all.size(); ++i) {
    py::dict s;
    s["unit"] = all[i].unit;
    s["mean"] = stats[i].mean();
    s["std"] = stats[i].std();
    s["min"] = stats[i].min;
    s["max"] = stats[i].max;
    summary[py::str(all[i].name)] = s;
  }
  py::dict out;
  out["channels"] = arrays;
  out["units"] = units;
  out["summary"] = summary;
  out["warnings"] = model.warnings;
  out["case_name"] = c.config().name;
  out["time_step"] = model.time_step;
  out["duration"] = duration;
  return out;
}

std::vector<KeyOverride> ParseOverrides(const std::vector<std::string>& set);

// SIGINT and SIGTERM during a fit set the fit's stop flag (the fit then
// ends after its iteration with the best estimate, as on the command
// line); the handlers before are restored after.
std::atomic<bool> g_fit_stop{false};
extern "C" void StopFit(int) { g_fit_stop.store(true); }

py::dict FitFile(const std::string& fit_path, const std::string& out,
                 const std::vector<std::string>& set,
                 const py::object& progress) {
  namespace fs = std::filesystem;
  FitJobOptions options;
  // progress: True prints the iterations on stderr, a callable is called
  // with each iteration's number and cost (an exception it raises stops
  // the fit and is raised again here)
  const bool callback = PyCallable_Check(progress.ptr()) != 0;
  options.progress = !callback && progress.cast<bool>();
  std::optional<py::error_already_set> callback_error;
  if (callback) {
    options.on_iteration = [&progress, &callback_error](int iteration,
                                                        double cost) {
      py::gil_scoped_acquire acquire;
      if (callback_error) return;
      try {
        progress(iteration, cost);
      } catch (py::error_already_set& e) {
        callback_error = std::move(e);
        g_fit_stop.store(true);
      }
    };
  }
  options.overrides = ParseOverrides(set);
  std::string dir = out;
  bool temporary = false;
  if (dir.empty()) {
    std::random_device rd;
    dir = (fs::temp_directory_path() /
           ("hydrofit_fit_" + std::to_string(rd()) + std::to_string(rd())))
              .string();
    temporary = true;
  }
  g_fit_stop.store(false);
  options.stop = &g_fit_stop;
  auto old_int = std::signal(SIGINT, StopFit);
  auto old_term = std::signal(SIGTERM, StopFit);
  FitJobResult r;
  try {
    py::gil_scoped_release release;  // the fit runs threads of its own
    r = RunFitJob(fit_path, dir, options);
  } catch (...) {
    std::signal(SIGINT, old_int);
    std::signal(SIGTERM, old_term);
    if (temporary) fs::remove_all(dir);
    throw;
  }
  std::signal(SIGINT, old_int);
  std::signal(SIGTERM, old_term);
  if (temporary) fs::remove_all(dir);
  if (callback_error) throw std::move(*callback_error);

  const FitResult& f = r.fit;
  py::dict params;
  for (size_t i = 0; i < f.names.size(); ++i) {
    py::dict p;
    p["start"] = f.start[i];
    p["value"] = f.value[i];
    p["std_error"] = f.std_error[i];
    p["std_error_robust"] =
        i < f.std_error_robust.size() ? f.std_error_robust[i] : NAN;
    p["at_bound"] = f.at_bound[i] < 0   ? py::object(py::str("lower"))
                    : f.at_bound[i] > 0 ? py::object(py::str("upper"))
                                        : py::object(py::none());
    params[py::str(f.names[i])] = p;
  }
  py::array_t<double> correlation(
      {static_cast<py::ssize_t>(f.correlation.rows()),
       static_cast<py::ssize_t>(f.correlation.cols())});
  for (Eigen::Index i = 0; i < f.correlation.rows(); ++i) {
    for (Eigen::Index j = 0; j < f.correlation.cols(); ++j) {
      correlation.mutable_at(i, j) = f.correlation(i, j);
    }
  }
  py::dict result;
  result["names"] = f.names;
  result["parameters"] = params;
  result["correlation"] = correlation;
  result["warnings"] = f.warnings;
  result["termination"] = f.termination;
  result["iterations"] = f.iterations;
  result["cost_before"] = f.initial_cost;
  result["cost_after"] = f.final_cost;
  result["residuals"] = f.residuals;
  result["jacobian_rank"] = f.rank;
  result["interrupted"] = f.interrupted;
  result["out"] = temporary ? py::object(py::none()) : py::object(py::str(dir));
  result["fitted_cases"] =
      temporary ? std::vector<std::string>{} : r.fitted_cases;
  return result;
}

// SIGINT and SIGTERM while a sensitivity run or a comparison runs (the GIL
// released, Python's handler cannot run): the job's stop flag, so that it
// ends within 100 steps and raises KeyboardInterrupt here; the handlers
// before are restored after.
std::atomic<int> g_job_stop{0};
extern "C" void StopJob(int signal) { g_job_stop.store(signal); }
class ScopedStopSignals {
 public:
  ScopedStopSignals()
      : old_int_(std::signal(SIGINT, StopJob)),
        old_term_(std::signal(SIGTERM, StopJob)) {
    g_job_stop.store(0);
  }
  ~ScopedStopSignals() {
    std::signal(SIGINT, old_int_);
    std::signal(SIGTERM, old_term_);
  }
  ScopedStopSignals(const ScopedStopSignals&) = delete;
  ScopedStopSignals& operator=(const ScopedStopSignals&) = delete;

 private:
  void (*old_int_)(int);
  void (*old_term_)(int);
};

std::vector<KeyOverride> ParseOverrides(const std::vector<std::string>& set) {
  std::vector<KeyOverride> overrides;
  for (const std::string& text : set) {
    KeyOverride o;
    std::string error;
    if (!ParseKeyOverride(text, &o, &error)) throw InputError("set: " + error);
    overrides.push_back(o);
  }
  return overrides;
}

// The sensitivity job into `out` (sensitivity.json, .csv, sweeps.csv): the
// case file with its overrides, the parameters file.
// progress: True for the job's lines on stderr, or a callable called with
// each line; what the callable raises stops the job (through its stop
// flag) and is raised again by Run.
class LineProgress {
 public:
  explicit LineProgress(const py::object& progress)
      : progress_(progress),
        callback_(PyCallable_Check(progress.ptr()) != 0) {}
  bool print() const { return !callback_ && progress_.cast<bool>(); }
  std::function<void(const std::string&)> sink() {
    if (!callback_) return {};
    return [this](const std::string& line) {
      py::gil_scoped_acquire acquire;
      if (error_) return;
      try {
        progress_(line);
      } catch (py::error_already_set& e) {
        error_ = std::move(e);
        g_job_stop.store(SIGINT);
      }
    };
  }
  // Runs job() with the GIL released; the callable's exception first.
  template <typename F>
  void Run(F job) {
    try {
      py::gil_scoped_release release;  // the jobs run threads of their own
      job();
    } catch (const InterruptedError&) {
      if (error_) throw std::move(*error_);
      throw;
    }
    if (error_) throw std::move(*error_);
  }

 private:
  py::object progress_;
  bool callback_;
  std::optional<py::error_already_set> error_;
};

void Sensitivity(const std::string& case_path, const std::string& params_path,
                 const std::string& out, const std::vector<std::string>& set,
                 bool sweep, const py::object& progress) {
  SensitivityJobOptions options;
  options.sweep = sweep;
  LineProgress lines(progress);
  options.progress = lines.print();
  options.on_progress = lines.sink();
  options.overrides = ParseOverrides(set);
  ScopedStopSignals signals;
  options.stop = &g_job_stop;
  lines.Run([&] { RunSensitivityJob(case_path, params_path, out, options); });
}

// The compare job into `out` (compare.json, the cases, the comparisons).
void Compare(const std::string& fit_path, const std::string& out,
             const std::string& values, double max_lag,
             const std::vector<std::string>& set, const py::object& progress) {
  CompareJobOptions options;
  options.values_path = values;
  options.max_lag = max_lag;
  LineProgress lines(progress);
  options.progress = lines.print();
  options.on_progress = lines.sink();
  options.overrides = ParseOverrides(set);
  ScopedStopSignals signals;
  options.stop = &g_job_stop;
  lines.Run([&] { RunCompareJob(fit_path, out, options); });
}

// The decay job into `out` (decay.json, decay_cycles.csv, fit_seed.yaml);
// the library checks every value (decay_job.cc, analysis/decay.cc).
void Decay(const std::string& record, const std::string& out,
           const std::string& channel, const std::string& dof,
           std::optional<double> mass, std::optional<double> added_mass,
           std::optional<double> stiffness, std::optional<double> start,
           std::optional<double> end, std::optional<double> equilibrium,
           std::optional<double> min_amplitude, bool full_cycles,
           const std::string& time_column) {
  DecayJobOptions o;
  o.channel = channel;
  o.dof = dof;
  o.mass = mass;
  o.added_mass = added_mass;
  o.stiffness = stiffness;
  o.t_start = start;
  o.t_end = end;
  o.equilibrium = equilibrium;
  o.min_amplitude = min_amplitude;
  o.basis = full_cycles ? DecrementBasis::kFullCycle
                        : DecrementBasis::kHalfCycle;
  o.time_column = time_column;
  if (start && end && !(*end > *start)) {
    throw InputError("decay: start " + py::repr(py::float_(*start))
                         .cast<std::string>() + " s, end " +
                     py::repr(py::float_(*end)).cast<std::string>() +
                     " s: expected start < end");
  }
  RunDecayJob(record, out, o);
}

// The spectrum job into `out` (spectrum.csv, spectrum.json, rao.csv); the
// library checks the Welch settings (signal/welch.cc) and the columns.
void Spectrum(const std::string& record, const std::string& out,
              const std::vector<std::string>& channels, double segment,
              int segment_samples, double overlap, const std::string& window,
              const std::string& detrend, const std::string& rao_input,
              std::optional<double> start, std::optional<double> end,
              const std::string& time_column, bool resample) {
  SpectrumJobOptions o;
  o.channels = channels;
  o.welch.segment_duration = segment;
  o.welch.segment_samples = segment_samples;
  o.welch.overlap = overlap;
  if (!signal::ParseWindow(window, &o.welch.window)) {
    throw InputError("spectrum: window: got '" + window +
                     "', expected one of " + signal::WindowNames());
  }
  if (!signal::ParseDetrend(detrend, &o.welch.detrend)) {
    throw InputError("spectrum: detrend: got '" + detrend +
                     "', expected none, mean or linear");
  }
  o.rao_input = rao_input;
  o.from = start;
  o.to = end;
  o.time_column = time_column;
  o.resample = resample;
  o.progress = false;
  RunSpectrumJob(record, out, o);
}

// The irf job into `out` (kernel.csv, reconstruction.csv, irf.json,
// state_space.csv); the library checks the kernel's and taper's settings.
void Irf(const std::string& database, const std::string& out,
         const std::string& format, double dt, double extent, double tau_max,
         double taper_fraction, bool state_space,
         const std::vector<double>& point) {
  IrfOptions o;
  o.database = database;
  if (!ParseDatabaseFormat(format, &o.format)) {
    throw InputError("irf: format: got '" + format +
                     "', expected auto, wamit, capytaine, nemoh or bemio");
  }
  if (point.size() != 3) {
    throw InputError("irf: point: got " + std::to_string(point.size()) +
                     " numbers, expected [x, y, z] [m]");
  }
  o.point = Eigen::Vector3d(point[0], point[1], point[2]);
  o.out_dir = out;
  o.kernel.dt = dt;
  o.kernel.tau_extent = extent;
  o.tau_max = tau_max;
  o.taper_fraction = taper_fraction;
  o.state_space = state_space;
  RunIrf(o);
}

}  // namespace
}  // namespace hydrofit

PYBIND11_MODULE(_hydrofit, m) {
  using namespace hydrofit;
  m.doc() = "hydrofit's library: cases, simulation and fits (docs/python.md)";
  m.attr("__version__") = HYDROFIT_VERSION;

  // the command line's errors, with its messages
  static py::exception<InputError> input_error(m, "InputError",
                                               PyExc_ValueError);
  static py::exception<DivergenceError> divergence_error(m, "DivergenceError",
                                                         PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const DivergenceError& e) {
      PyErr_SetString(divergence_error.ptr(), e.what());
    } catch (const InterruptedError&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });

  py::class_<PyCase>(m, "Case")
      .def_static("from_yaml", &PyCase::FromYaml, py::arg("text"),
                  py::arg("source") = "<string>.yaml")
      .def("set",
           [](PyCase& c, const std::string& key, const py::object& value) {
             c.Set(key, YamlText(value));
           },
           py::arg("key"), py::arg("value"))
      .def("to_yaml", &PyCase::ToYaml)
      .def_property_readonly("name",
                             [](const PyCase& c) { return c.config().name; })
      .def_property_readonly("path", &PyCase::path)
      .def_property_readonly("overrides", &PyCase::Overrides)
      .def_property_readonly("_from_text", &PyCase::from_text)
      .def("__repr__", [](const PyCase& c) {
        return "<hydrofit.Case '" + c.config().name + "' from " + c.path() +
               ">";
      });

  m.def("read_case", &PyCase::FromFile, py::arg("path"));
  m.def("_simulate", &SimulateCase, py::arg("case"),
        py::arg("channels") = std::vector<std::string>{},
        py::arg("progress") = py::none());
  m.def("_sensitivity", &Sensitivity, py::arg("case_path"),
        py::arg("params_path"), py::arg("out"), py::arg("set"),
        py::arg("sweep"), py::arg("progress"));
  m.def("_compare", &Compare, py::arg("fit_file"), py::arg("out"),
        py::arg("values"), py::arg("max_lag"), py::arg("set"),
        py::arg("progress"));
  m.def("_decay", &Decay, py::arg("record"), py::arg("out"),
        py::arg("channel"), py::arg("dof"), py::arg("mass"),
        py::arg("added_mass"), py::arg("stiffness"), py::arg("start"),
        py::arg("end"), py::arg("equilibrium"), py::arg("min_amplitude"),
        py::arg("full_cycles"), py::arg("time_column"));
  m.def("_spectrum", &Spectrum, py::arg("record"), py::arg("out"),
        py::arg("channels"), py::arg("segment"), py::arg("segment_samples"),
        py::arg("overlap"), py::arg("window"), py::arg("detrend"),
        py::arg("rao_input"), py::arg("start"), py::arg("end"),
        py::arg("time_column"), py::arg("resample"));
  m.def("_irf", &Irf, py::arg("database"), py::arg("out"),
        py::arg("format"), py::arg("dt"), py::arg("extent"),
        py::arg("tau_max"), py::arg("taper_fraction"),
        py::arg("state_space"), py::arg("point"));
  m.def("_fit_record_names", [](const std::string& fit_file) {
    std::vector<std::string> names;
    for (const FitRecordConfig& r : ReadFitConfig(fit_file).records) {
      names.push_back(r.name);
    }
    return names;
  });
  m.def("_fit", &FitFile, py::arg("fit_file"), py::arg("out") = "",
        py::arg("set") = std::vector<std::string>{},
        py::arg("progress") = py::bool_(false));
}
