"""Tests of the Python module (src/python, docs/python.md): the same numbers
as the command line, edits checked like the file's keys, errors with the
command line's messages, Ctrl-C, and the fit's results.

Run by ctest (PythonModule) with PYTHONPATH=build/python; HYDROFIT_CLI
names the command, HYDROFIT_SOURCE_DIR the source tree."""

import json
import os
import subprocess

import numpy as np
import pytest

import hydrofit

SOURCE = os.environ["HYDROFIT_SOURCE_DIR"]
CLI = os.environ["HYDROFIT_CLI"]
TLP = os.path.join(SOURCE, "data", "issc_tlp", "regular_current.yaml")


def cli(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True)


def read_csv(path):
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    names = [h.split(" [")[0] for h in header]
    return {n: data[:, i] for i, n in enumerate(names)}


def assert_csv_close(python, csv):
    # timeseries.csv holds 9 significant digits: a value and its CSV text
    # differ by at most 5e-9 of the value (and of the channel's scale for
    # values near zero)
    scale = np.max(np.abs(csv)) if np.any(csv) else 1.0
    np.testing.assert_allclose(python, csv, rtol=1e-8, atol=1e-8 * scale)


def test_version_is_the_commands():
    out = cli("--version").stdout
    assert hydrofit.__version__ in out


def test_simulate_gives_the_command_lines_numbers(tmp_path):
    # the tutorial's first forward run (docs/tutorial.md), all 400 s
    run = hydrofit.simulate(hydrofit.read_case(TLP))
    r = cli("simulate", TLP, "--out", str(tmp_path), "--quiet")
    assert r.returncode == 0, r.stderr
    csv = read_csv(tmp_path / "timeseries.csv")
    assert list(run.channels) == list(csv)  # the same columns, in order
    for name, values in csv.items():
        assert_csv_close(run[name], values)
    assert run.units["heave"] == "m" and run.units["pitch"] == "deg"
    summary = json.loads((tmp_path / "summary.json").read_text())
    for name, s in summary["channels"].items():
        for key in ("mean", "std", "min", "max"):
            # summary.json: 10 significant digits of the same statistics
            assert run.summary[name][key] == pytest.approx(
                s[key], rel=1e-9, abs=1e-9 * (abs(s["max"]) + abs(s["min"])))
    assert len(run.time) == summary["samples"]
    assert run.time[-1] == pytest.approx(summary["duration_s"])
    assert np.ptp(run["heave"]) > 0.01  # the platform moves


def test_channels_pick_columns_by_name_or_glob():
    case = hydrofit.read_case(TLP)
    case.set("simulation.duration", 5)
    run = hydrofit.simulate(case, channels=["heave", "tendon_*_tension"])
    assert list(run.channels) == ["time", "heave", "tendon_t1_tension",
                                  "tendon_t2_tension", "tendon_t3_tension",
                                  "tendon_t4_tension"]
    assert "surge" in run.summary  # statistics of every channel
    with pytest.raises(hydrofit.InputError, match="nosuch"):
        hydrofit.simulate(case, channels=["nosuch"])


def test_set_is_checked_like_the_files_keys():
    case = hydrofit.read_case(TLP)
    case.set("waves.height", 4.5)
    assert "height: 4.5" in case.to_yaml()
    assert case.overrides == ["waves.height=4.5"]
    with pytest.raises(hydrofit.InputError) as e:
        case.set("waves.height", "abc")
    # the command line's message for the same --set
    r = cli("simulate", TLP, "--set", "waves.height=abc", "--out", "/nonexistent/x")
    assert r.returncode == 1
    assert str(e.value) in r.stderr, (str(e.value), r.stderr)
    assert case.overrides == ["waves.height=4.5"]  # the bad edit undone
    with pytest.raises(hydrofit.InputError, match="unknown key 'hieght'"):
        case.set("waves.hieght", 4)
    # lists and booleans as YAML
    case.set("platform.cog", [0.0, 0.0, -8.0])
    assert "[0, 0, -8]" in case.to_yaml().replace(".0", "")


def test_a_case_from_yaml_text_and_its_round_trip():
    text = open(TLP).read()
    case = hydrofit.Case.from_yaml(text, source=TLP)  # base: beside TLP
    case.set("simulation.duration", 10)
    again = hydrofit.Case.from_yaml(case.to_yaml(), source=TLP)
    a, b = hydrofit.simulate(case), hydrofit.simulate(again)
    for name in a.channels:
        np.testing.assert_array_equal(a[name], b[name])  # bit for bit


def test_errors_carry_the_command_lines_message():
    missing = os.path.join(SOURCE, "no_such_case.yaml")
    with pytest.raises(hydrofit.InputError) as e:
        hydrofit.read_case(missing)
    assert isinstance(e.value, ValueError)
    r = cli("simulate", missing, "--out", "/nonexistent/x")
    assert r.returncode == 1 and str(e.value) in r.stderr
    with pytest.raises(hydrofit.InputError, match="^bad.yaml:2: YAML syntax error"):
        hydrofit.Case.from_yaml("waves: [\n", source="bad.yaml")


def test_progress_is_reported_and_ctrl_c_stops_the_run():
    case = hydrofit.read_case(TLP)
    case.set("simulation.duration", 20)
    seen = []
    hydrofit.simulate(case, progress=lambda t, d: seen.append((t, d)))
    assert seen and seen[-1][1] == pytest.approx(20.0)
    assert all(a[0] <= b[0] for a, b in zip(seen, seen[1:]))

    def interrupt(t, duration):
        if t > 5.0:
            raise KeyboardInterrupt
    with pytest.raises(KeyboardInterrupt):
        hydrofit.simulate(case, progress=interrupt)


def test_fit_gives_the_command_lines_values(tmp_path):
    fit_file = os.path.join(SOURCE, "data", "issc_tlp", "fit_example",
                            "fit_cd.yaml")
    result = hydrofit.fit(fit_file, out=tmp_path / "py")
    r = cli("fit", fit_file, "--out", str(tmp_path / "cli"), "--quiet")
    assert r.returncode == 0, r.stderr
    fit_json = json.loads((tmp_path / "cli" / "fit.json").read_text())
    assert result.names == [p["name"] for p in fit_json["parameters"]]
    for p in fit_json["parameters"]:
        # fit.json: 10 significant digits of the same solve
        assert result.values[p["name"]] == pytest.approx(p["value"], rel=1e-9)
        assert result.std_errors[p["name"]] == pytest.approx(p["std_error"],
                                                             rel=1e-9)
    assert result.values["cd.columns"] == pytest.approx(1.0, abs=0.02)
    assert result.correlation.shape == (1, 1)
    assert result.warnings == fit_json["warnings"]
    assert (tmp_path / "py" / "fit.json").exists()
    assert not result.interrupted
    # without out, nothing is kept
    again = hydrofit.fit(fit_file)
    assert again.out is None and again.values == result.values


def test_the_docs_session_runs_as_written(tmp_path, monkeypatch):
    # docs/python.md's ```python blocks, in order, in one namespace, from a
    # folder where data/ is the repository's (its out/ goes to tmp_path)
    page = open(os.path.join(SOURCE, "docs", "python.md")).read()
    blocks, inside, lines = [], False, []
    for line in page.splitlines():
        if line.strip() == "```python":
            inside, lines = True, []
        elif inside and line.strip() == "```":
            inside = False
            blocks.append("\n".join(lines))
        elif inside:
            lines.append(line)
    assert len(blocks) >= 4
    os.symlink(os.path.join(SOURCE, "data"), tmp_path / "data")
    monkeypatch.chdir(tmp_path)
    namespace = {}
    for block in blocks:
        exec(compile(block, "docs/python.md", "exec"), namespace)
    assert namespace["result"].values["cd.columns"] == pytest.approx(1.0,
                                                                     abs=0.02)
    assert (tmp_path / "out" / "python" / "fit" / "fit.json").exists()


def strip_runs(d):
    # what differs between two runs of one job: the wall time, the paths
    if isinstance(d, dict):
        return {k: strip_runs(v) for k, v in d.items()
                if k not in ("wall_time_s", "started_at") and not
                k.endswith("_file") and k not in ("case", "comparison")}
    if isinstance(d, list):
        return [strip_runs(v) for v in d]
    return d


def test_sensitivity_gives_the_command_lines_derivatives(tmp_path):
    folder = os.path.join(SOURCE, "data", "issc_tlp", "sensitivity_example")
    case_file = os.path.join(folder, "case.yaml")
    params = os.path.join(folder, "params.yaml")
    r = cli("sensitivity", case_file, "--params", params, "--no-sweep",
            "--set", "simulation.duration=60", "--out", str(tmp_path / "cli"),
            "--quiet")
    assert r.returncode == 0, r.stderr
    expected = json.loads((tmp_path / "cli" / "sensitivity.json").read_text())
    case = hydrofit.read_case(case_file)
    case.set("simulation.duration", 60)
    got = hydrofit.sensitivity(case, params, sweep=False)
    assert strip_runs(got) == strip_runs(expected)
    assert got["overrides"] == ["simulation.duration=60"]
    # a case from text runs as its resolved YAML: the same numbers
    text_case = hydrofit.Case.from_yaml(case.to_yaml(), source=case_file)
    again = hydrofit.sensitivity(text_case, params, sweep=False)
    assert again["statistics"] == got["statistics"]


def test_compare_at_fitted_values(tmp_path):
    fit_file = os.path.join(SOURCE, "data", "issc_tlp", "fit_example",
                            "fit_cd.yaml")
    result = hydrofit.fit(fit_file, out=tmp_path / "fit")
    at_start = hydrofit.compare(fit_file)
    at_fit = hydrofit.compare(fit_file, values=result)
    r = cli("compare", fit_file, "--values", str(tmp_path / "fit" / "fit.json"),
            "--out", str(tmp_path / "cli"), "--quiet")
    assert r.returncode == 0, r.stderr
    expected = json.loads((tmp_path / "cli" / "compare.json").read_text())
    assert strip_runs(at_fit["records"]) == strip_runs(expected["records"])
    # the fitted C_d predicts the record better than the start
    assert at_fit["records"][0]["r2_mean"] > at_start["records"][0]["r2_mean"]
    with pytest.raises(hydrofit.InputError, match="max-lag"):
        hydrofit.compare(fit_file, max_lag=-1.0)
    with pytest.raises(hydrofit.InputError, match="without out"):
        hydrofit.compare(fit_file, values=hydrofit.fit(fit_file))


def test_a_record_from_numpy_arrays_fits_as_its_file(tmp_path):
    folder = os.path.join(SOURCE, "data", "issc_tlp", "fit_example")
    fit_file = os.path.join(folder, "fit_cd.yaml")
    record = os.path.join(folder, "record.csv")
    with open(record) as f:
        lines = [line for line in f if not line.startswith("#")]
    headers = lines[0].strip().split(",")
    data = np.loadtxt(lines[1:], delimiter=",")
    table = {h: data[:, i] for i, h in enumerate(headers)}
    from_arrays = hydrofit.fit(fit_file, records={"regular": table})
    from_file = hydrofit.fit(fit_file)
    # the file's text holds the arrays' values exactly: the same fit
    assert from_arrays.values == from_file.values
    assert from_arrays.std_errors == from_file.std_errors
    with pytest.raises(hydrofit.InputError, match="no record 'other'"):
        hydrofit.fit(fit_file, records={"other": table})
    short = dict(table)
    short[headers[1]] = short[headers[1]][:-1]
    with pytest.raises(hydrofit.InputError, match="expected one length"):
        hydrofit.fit(fit_file, records={"regular": short})


def test_decay_and_spectrum_give_the_command_lines_results(tmp_path):
    record = os.path.join(SOURCE, "data", "decay_example", "record.csv")
    got = hydrofit.decay(record, "heave", mass=402516.56)
    r = cli("decay", record, "--channel", "heave", "--mass", "402516.56",
            "--out", str(tmp_path / "decay"), "--quiet")
    assert r.returncode == 0, r.stderr
    expected = json.loads((tmp_path / "decay" / "decay.json").read_text())
    cycles = got.pop("cycles")
    seed = got.pop("fit_seed_yaml")
    assert got.pop("fit_seed") is None and expected.pop("fit_seed")
    assert strip_runs(got) == strip_runs(expected)
    assert seed == (tmp_path / "decay" / "fit_seed.yaml").read_text()
    assert len(next(iter(cycles.values()))) == expected["cycles_used"]
    with pytest.raises(hydrofit.InputError, match="mass must be positive"):
        hydrofit.decay(record, "heave", mass=-1.0)
    with pytest.raises(hydrofit.InputError, match="expected start < end"):
        hydrofit.decay(record, "heave", start=10.0, end=5.0)

    spec = hydrofit.spectrum(record, channels=["heave"], overlap=0.6)
    r = cli("spectrum", record, "--channels", "heave", "--overlap", "0.6",
            "--out", str(tmp_path / "spec"), "--quiet")
    assert r.returncode == 0, r.stderr
    expected = json.loads((tmp_path / "spec" / "spectrum.json").read_text())
    spectra = spec.pop("spectra")
    assert strip_runs(spec) == strip_runs(expected)
    csv = read_csv(tmp_path / "spec" / "spectrum.csv")
    omega = next(iter(spectra.values()))
    np.testing.assert_array_equal(omega, csv["omega"])
    with pytest.raises(hydrofit.InputError, match="overlap"):
        hydrofit.spectrum(record, overlap=0.99)
    with pytest.raises(hydrofit.InputError, match="window"):
        hydrofit.spectrum(record, window="triangle")


def test_irf_gives_the_command_lines_kernel(tmp_path):
    database = os.path.join(SOURCE, "data", "hemisphere_r1_wamit", "sphere")
    got = hydrofit.irf(database, extent=20.0, tau_max=10.0)
    r = cli("irf", database, "--extent", "20", "--tau-max", "10",
            "--out", str(tmp_path), "--quiet")
    assert r.returncode == 0, r.stderr
    expected = json.loads((tmp_path / "irf.json").read_text())
    kernel = got.pop("kernel")
    got.pop("reconstruction")
    assert strip_runs(got) == strip_runs(expected)
    csv = read_csv(tmp_path / "kernel.csv")
    assert_csv_close(kernel["L33 [kg/s^2]"], csv["L33"])
    # the library refuses what the command line refuses, state space or not
    with pytest.raises(hydrofit.InputError, match="--taper-fraction"):
        hydrofit.irf(database, taper_fraction=0.0)
    with pytest.raises(hydrofit.InputError, match="option dt"):
        hydrofit.irf(database, dt=-1.0)


def test_fit_progress_callback_and_ctrl_c():
    import signal
    fit_file = os.path.join(SOURCE, "data", "issc_tlp", "fit_example",
                            "fit_cd.yaml")
    seen = []
    result = hydrofit.fit(fit_file, progress=lambda i, cost: seen.append(
        (i, cost)))
    assert seen[0][0] == 0 and len(seen) >= result.iterations
    assert seen[-1][1] == pytest.approx(result.cost_after, rel=1e-6)

    def stop_at_one(i, cost):
        if i == 1:
            raise RuntimeError("enough")
    with pytest.raises(RuntimeError, match="enough"):
        hydrofit.fit(fit_file, progress=stop_at_one)

    def ctrl_c(i, cost):
        if i == 1:
            os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C would
    stopped = hydrofit.fit(fit_file, progress=ctrl_c)
    # the fit ends after the iteration with its best estimate, and
    # Python's own handler is back
    assert stopped.interrupted
    assert stopped.iterations < result.iterations + 2
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_ctrl_c_stops_a_sensitivity_run():
    # (a comparison stops the same way, through the same stop flag of its
    # record's run; its runs are too short here to interrupt reliably)
    import signal
    import threading
    import time
    folder = os.path.join(SOURCE, "data", "issc_tlp", "sensitivity_example")
    case = hydrofit.read_case(os.path.join(folder, "case.yaml"))
    case.set("simulation.duration", 20000)  # minutes of work, stopped at once
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        hydrofit.sensitivity(case, os.path.join(folder, "params.yaml"),
                             sweep=False)
    assert time.monotonic() - started < 60.0
    timer.join()
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_progress_lines_of_a_sensitivity_run_and_a_comparison():
    folder = os.path.join(SOURCE, "data", "issc_tlp", "sensitivity_example")
    case = hydrofit.read_case(os.path.join(folder, "case.yaml"))
    case.set("simulation.duration", 60)  # its statistics' window ends there
    lines = []
    hydrofit.sensitivity(case, os.path.join(folder, "params.yaml"),
                         sweep=False, progress=lines.append)
    assert lines[0].startswith("sensitivity: nominal run")
    assert any("Jet pass 1 done" in line for line in lines)

    def refuse(line):
        raise ValueError("not now: " + line)
    with pytest.raises(ValueError, match="not now: sensitivity: nominal"):
        hydrofit.sensitivity(case, os.path.join(folder, "params.yaml"),
                             sweep=False, progress=refuse)

    fit_file = os.path.join(SOURCE, "data", "issc_tlp", "fit_example",
                            "fit_cd.yaml")
    lines = []
    hydrofit.compare(fit_file, progress=lines.append)
    assert lines[0].startswith("compare: 1 parameter at their start")
    assert any(line.startswith("compare: record 'regular':") for line in lines)
