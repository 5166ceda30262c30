"""hydrofit from Python: read and edit cases, simulate, fit (docs/python.md).

The module calls the same library as the ``hydrofit`` command, so a run or a
fit gives the command line's numbers. Errors raise ``hydrofit.InputError``
(bad input; a ``ValueError``) or ``hydrofit.DivergenceError`` (a run that
blew up; a ``RuntimeError``) with the command line's message; Ctrl-C raises
``KeyboardInterrupt`` (a fit stops after its iteration, as on the command
line).
"""

from ._hydrofit import (Case, DivergenceError, InputError, __version__,
                        read_case)
from . import _hydrofit

import contextlib
import json
import os
import tempfile

__all__ = ["Case", "DivergenceError", "InputError", "Simulation", "FitResult",
           "read_case", "simulate", "fit", "sensitivity", "compare",
           "decay", "spectrum", "irf", "__version__"]


class Simulation:
    """The result of :func:`simulate`.

    ``channels``: name -> numpy array, one value per output step (the
    columns of ``timeseries.csv``, ``time`` first); ``units``: name -> unit;
    ``summary``: name -> {unit, mean, std, min, max} over the whole run
    (``summary.json``'s ``channels``, every channel even when ``channels``
    picked some); ``warnings``: the model's warnings.
    """

    def __init__(self, raw):
        self.channels = raw["channels"]
        self.units = raw["units"]
        self.summary = raw["summary"]
        self.warnings = list(raw["warnings"])
        self.case_name = raw["case_name"]
        self.time_step = raw["time_step"]
        self.duration = raw["duration"]

    @property
    def time(self):
        """The output times [s]."""
        return self.channels["time"]

    def __getitem__(self, name):
        return self.channels[name]

    def to_dataframe(self):
        """The channels as a pandas DataFrame indexed by time, its columns
        named "name [unit]" as in timeseries.csv (pandas is needed for this
        method only)."""
        import pandas  # optional: only this method needs it
        columns = {f"{n} [{self.units[n]}]": v
                   for n, v in self.channels.items() if n != "time"}
        return pandas.DataFrame(columns, index=pandas.Index(self.time,
                                                            name="time [s]"))

    def __repr__(self):
        return (f"<hydrofit.Simulation '{self.case_name}': "
                f"{len(self.time)} samples of {len(self.channels)} channels>")


def simulate(case, channels=None, progress=None):
    """Runs a case (a :class:`Case`, or the path of a case file) and returns
    a :class:`Simulation`. ``channels``: names or shell globs of the
    channels to keep (``time`` always; default all), as ``simulate
    --channels``; ``progress(t, duration)`` is called as the run goes."""
    if not isinstance(case, Case):
        case = read_case(str(case))
    return Simulation(_hydrofit._simulate(case, list(channels or []),
                                          progress))


class FitResult:
    """The result of :func:`fit`: ``values``, ``std_errors`` (name ->
    value, SI units as fit.json), ``parameters`` (name -> start, value,
    std_error, std_error_robust, at_bound), ``names`` (their order),
    ``correlation`` (numpy, in that order), ``warnings``, ``termination``,
    ``iterations``, ``cost_before``, ``cost_after``, ``interrupted``, and
    ``out`` (the folder of fit.json and the fitted cases, or None)."""

    def __init__(self, raw):
        self.__dict__.update(raw)
        self.warnings = list(raw["warnings"])
        self.values = {n: p["value"] for n, p in self.parameters.items()}
        self.std_errors = {n: p["std_error"]
                           for n, p in self.parameters.items()}

    def __repr__(self):
        body = ", ".join(f"{n} = {self.values[n]:.6g} +- "
                         f"{self.std_errors[n]:.2g}" for n in self.names)
        return f"<hydrofit.FitResult {body}>"


def _write_record(path, table):
    """A record file (docs/fit_reference.md, "name [unit]" headers) from a
    pandas DataFrame or a dict of 1-D arrays keyed by such headers."""
    import numpy
    if hasattr(table, "columns") and hasattr(table, "to_numpy"):  # pandas
        headers = [str(c) for c in table.columns]
        columns = [table[c].to_numpy(dtype=float) for c in table.columns]
    else:
        headers = [str(k) for k in table]
        columns = [numpy.asarray(v, dtype=float) for v in table.values()]
    lengths = {len(c) for c in columns}
    if len(lengths) != 1:
        raise InputError(f"records: the columns of {os.path.basename(path)} "
                         f"have {sorted(lengths)} values; expected one "
                         "length for all")
    with open(path, "w") as f:
        f.write(",".join(headers) + "\n")
        for row in zip(*columns):
            f.write(",".join(repr(float(x)) for x in row) + "\n")


def fit(fit_file, out=None, set=(), progress=False, records=None):
    """Fits a fit file (docs/fit_reference.md) as ``hydrofit fit`` does and
    returns a :class:`FitResult`. ``out``: a folder for fit.json, the fitted
    cases and the comparisons (default: none kept); ``set``: the fit file's
    overrides, as ``--set KEY.PATH=VALUE`` texts; ``progress``: True for
    the iterations on stderr, or a callable called with each iteration's
    number and cost (what it raises stops the fit and is raised).
    ``records``: {record name: table} in place of the
    files the fit file names, a table being a pandas DataFrame or a dict of
    numpy arrays whose keys are the file's headers ("time [s]", "surge
    [m]", ...)."""
    overrides = [str(s) for s in set]
    with tempfile.TemporaryDirectory(prefix="hydrofit_records_") as tmp:
        if records:
            names = _hydrofit._fit_record_names(str(fit_file))
            for name, table in records.items():
                if name not in names:
                    raise InputError(f"records: no record '{name}' in "
                                     f"{fit_file}; expected one of "
                                     f"{', '.join(names)}")
                path = os.path.join(tmp, f"{name}.csv")
                _write_record(path, table)
                overrides.append(f"records.{names.index(name)}.file={path}")
        return FitResult(_hydrofit._fit(str(fit_file), "" if out is None
                                        else str(out), overrides,
                                        progress if callable(progress)
                                        else bool(progress)))


@contextlib.contextmanager
def _out_dir(out):
    """`out` made if missing, or a temporary folder removed afterwards."""
    if out is not None:
        yield str(out)
    else:
        with tempfile.TemporaryDirectory(prefix="hydrofit_") as tmp:
            yield os.path.join(tmp, "out")


def _read_json(folder, name):
    with open(os.path.join(folder, name)) as f:
        return json.load(f)


def _progress(progress):
    """True/False, or a callable (called with each progress line)."""
    return progress if callable(progress) else bool(progress)


def sensitivity(case, params, out=None, sweep=True, set=(), progress=False):
    """The derivatives of response statistics with respect to the
    coefficients, as ``hydrofit sensitivity CASE --params PARAMS``
    (docs/sensitivity.md). ``case``: a :class:`Case` or a case file;
    ``params``: the parameters file; ``sweep=False``: no sweeps;
    ``set``: overrides of the case's keys; ``progress``: True for the
    progress lines on stderr, or a callable called with each line (what
    it raises stops the run and is raised). Returns the content of
    sensitivity.json as a dict (``out`` keeps the files)."""
    overrides = [str(s) for s in set]
    with _out_dir(out) as folder, tempfile.TemporaryDirectory() as tmp:
        if isinstance(case, Case):
            if case._from_text:  # a case from text: its resolved YAML
                path = os.path.join(tmp, "case.yaml")
                with open(path, "w") as f:
                    f.write(case.to_yaml())
                case_path, overrides = path, overrides
            else:
                case_path, overrides = case.path, case.overrides + overrides
        else:
            case_path = str(case)
        _hydrofit._sensitivity(case_path, str(params), folder, overrides,
                               bool(sweep), _progress(progress))
        return _read_json(folder, "sensitivity.json")


def compare(fit_file, out=None, values=None, max_lag=0.0, set=(),
            progress=False):
    """A prediction against the records of a fit file without fitting, as
    ``hydrofit compare`` (docs/compare.md): the parameters at their start
    values, or at those of ``values`` (a fit.json, or a :class:`FitResult`
    fitted with ``out``); ``max_lag`` [s]: search the best time lag.
    Returns the content of compare.json as a dict."""
    if isinstance(values, FitResult):
        if values.out is None:
            raise InputError("compare: values: a FitResult fitted without "
                             "out has no fit.json; expected fit(..., out=DIR)"
                             " or the path of a fit.json")
        values = os.path.join(values.out, "fit.json")
    with _out_dir(out) as folder:
        _hydrofit._compare(str(fit_file), folder,
                           "" if values is None else str(values),
                           float(max_lag), [str(s) for s in set],
                           _progress(progress))
        return _read_json(folder, "compare.json")


def _read_table(path):
    """A CSV hydrofit wrote: {"name [unit]": numpy array}."""
    import numpy
    with open(path) as f:
        lines = [line for line in f if not line.startswith("#")]
    headers = lines[0].strip().split(",")
    data = numpy.loadtxt(lines[1:], delimiter=",", ndmin=2) if lines[1:] \
        else numpy.zeros((0, len(headers)))
    return {h: data[:, i] for i, h in enumerate(headers)}


def decay(record, channel, out=None, dof=None, mass=None, added_mass=None,
          stiffness=None, start=None, end=None, equilibrium=None,
          min_amplitude=None, full_cycles=False, time_column="time"):
    """Free-decay analysis of a record's channel, as ``hydrofit decay``
    (docs/decay.md; the keywords are its options, ``start``/``end`` its
    ``--from``/``--to``). Returns decay.json's content as a dict, with
    ``cycles`` added: decay_cycles.csv as {"name [unit]": numpy array},
    and ``fit_seed_yaml``: fit_seed.yaml's text when it is written."""
    with _out_dir(out) as folder:
        _hydrofit._decay(str(record), folder, str(channel), dof or "", mass,
                         added_mass, stiffness, start, end, equilibrium,
                         min_amplitude, bool(full_cycles), str(time_column))
        result = _read_json(folder, "decay.json")
        result["cycles"] = _read_table(os.path.join(folder,
                                                    "decay_cycles.csv"))
        if result.get("fit_seed"):  # its text, for a fit file
            with open(result["fit_seed"]) as f:
                result["fit_seed_yaml"] = f.read()
            if out is None:
                result["fit_seed"] = None  # the folder is gone
        return result


def spectrum(record, out=None, channels=(), segment=None,
             segment_samples=None, overlap=0.5, window="hann",
             detrend="mean", rao_input=None, start=None, end=None,
             time_column="time", resample=False):
    """Welch spectra, moments and statistics of a record's channels (and
    RAOs against ``rao_input``), as ``hydrofit spectrum``
    (docs/spectrum.md; the keywords are its options). Returns
    spectrum.json's content as a dict, with ``spectra`` (spectrum.csv) and,
    with ``rao_input``, ``rao`` (rao.csv) added as {"name [unit]": numpy
    array}."""
    if segment is not None and segment_samples is not None:
        raise InputError("spectrum: segment and segment_samples both given; "
                         "expected one of them")
    with _out_dir(out) as folder:
        _hydrofit._spectrum(str(record), folder, [str(c) for c in channels],
                            float(segment or 0.0), int(segment_samples or 0),
                            float(overlap), str(window), str(detrend),
                            rao_input or "", start, end, str(time_column),
                            bool(resample))
        result = _read_json(folder, "spectrum.json")
        result["spectra"] = _read_table(os.path.join(folder, "spectrum.csv"))
        if rao_input:
            result["rao"] = _read_table(os.path.join(folder, "rao.csv"))
        return result


def irf(database, out=None, format="auto", dt=0.05, extent=60.0,
        tau_max=30.0, taper_fraction=0.2, state_space=False,
        point=(0.0, 0.0, 0.0)):
    """The radiation kernel of a BEM database and its check, as ``hydrofit
    irf`` (docs/outputs.md "hydrofit irf outputs"; the keywords are its
    options). Returns irf.json's content as a dict, with ``kernel``
    (kernel.csv) and ``reconstruction`` (reconstruction.csv) added as
    {"name [unit]": numpy array}."""
    with _out_dir(out) as folder:
        _hydrofit._irf(str(database), folder, str(format), float(dt),
                       float(extent), float(tau_max), float(taper_fraction),
                       bool(state_space), [float(x) for x in point])
        result = _read_json(folder, "irf.json")
        result["kernel"] = _read_table(os.path.join(folder, "kernel.csv"))
        result["reconstruction"] = _read_table(
            os.path.join(folder, "reconstruction.csv"))
        return result
