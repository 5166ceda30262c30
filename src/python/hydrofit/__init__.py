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
           "__version__"]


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
    overrides, as ``--set KEY.PATH=VALUE`` texts; ``progress``: the
    iterations on stderr. ``records``: {record name: table} in place of the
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
                                        bool(progress)))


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


def sensitivity(case, params, out=None, sweep=True, set=(), progress=False):
    """The derivatives of response statistics with respect to the
    coefficients, as ``hydrofit sensitivity CASE --params PARAMS``
    (docs/sensitivity.md). ``case``: a :class:`Case` or a case file;
    ``params``: the parameters file; ``sweep=False``: no sweeps;
    ``set``: overrides of the case's keys. Returns the content of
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
                               bool(sweep), bool(progress))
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
                           bool(progress))
        return _read_json(folder, "compare.json")
