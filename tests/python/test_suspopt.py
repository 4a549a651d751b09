"""The Python module as a user meets it (docs/python.md): what analyze() returns is what the
command line writes, errors are the command line's one line, and the help says how to call it.
Run by ctest (python_module) with PYTHONPATH at the build tree's package and SUSPOPT_CLI at the
suspopt command."""
import json
import os
import pathlib
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import suspopt

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"
CLI = os.environ.get("SUSPOPT_CLI", str(ROOT / "build" / "apps" / "suspopt"))


def cli_columns(tmp_path, *args):
    """The columns `suspopt analyze ARGS --out x.json` writes, at full precision, in the order of
    the CSV's header (`--out x.csv`)."""
    out, csv = tmp_path / "curves.json", tmp_path / "curves.csv"
    run = subprocess.run([CLI, "analyze", *map(str, args), "--out", str(out), "--quiet"],
                         capture_output=True, text=True)
    subprocess.run([CLI, "analyze", *map(str, args), "--out", str(csv), "--quiet"],
                   capture_output=True, text=True)
    if not out.exists():
        return run, None
    columns = json.loads(out.read_text())["columns"]
    header = csv.read_text().splitlines()[0].split(",")
    assert sorted(header) == sorted(columns)
    return run, {name: columns[name] for name in header}


def assert_same_columns(python, cli):
    assert list(python) == list(cli)
    for name, values in cli.items():
        np.testing.assert_allclose(python[name], np.asarray(values, dtype=float),
                                   rtol=0, atol=1e-12, err_msg=name)


@pytest.mark.parametrize("example", ["paper_3link_rear.yaml", "mcpherson_front.yaml",
                                     "double_wishbone_front.yaml", "pushrod_front.yaml"])
def test_analyze_is_the_command_lines_output(tmp_path, example):
    mechanism = suspopt.load(str(EXAMPLES / example))
    start, end, step = mechanism.travel
    run, cli = cli_columns(tmp_path, EXAMPLES / example)
    assert run.returncode == 0, run.stderr
    columns = mechanism.analyze(as_frame=False)
    assert isinstance(columns["d_toe_deg"], np.ndarray)
    assert columns["travel_mm"].dtype == np.float64
    assert columns["travel_mm"].shape == (round((end - start) / step) + 1,)
    assert_same_columns(columns, cli)


def test_travel_and_rack_options_are_the_command_lines(tmp_path):
    mechanism = suspopt.load(str(EXAMPLES / "double_wishbone_front.yaml"))
    assert mechanism.has_steering
    _, cli = cli_columns(tmp_path, EXAMPLES / "double_wishbone_front.yaml", "--travel", "-20:20:5")
    assert_same_columns(mechanism.analyze(travel=(-20, 20, 5), as_frame=False), cli)
    _, cli = cli_columns(tmp_path, EXAMPLES / "double_wishbone_front.yaml", "--rack", "-30:30:10")
    rack = mechanism.analyze(rack=(-30, 30, 10), as_frame=False)
    assert "rack_mm" in rack
    assert_same_columns(rack, cli)


def test_a_bad_file_raises_the_command_lines_line(tmp_path):
    bad = tmp_path / "bad.yaml"
    text = (EXAMPLES / "paper_3link_rear.yaml").read_text().replace("radius: 260.0", "radius: -1")
    bad.write_text(text)
    run = subprocess.run([CLI, "analyze", str(bad)], capture_output=True, text=True)
    assert run.returncode == 1
    with pytest.raises(suspopt.InputError) as raised:
        suspopt.load(str(bad))
    assert isinstance(raised.value, ValueError)
    assert run.stderr == f"suspopt: {raised.value}\n"
    assert str(raised.value).startswith(f"{bad}:20: wheel.radius: ")
    with pytest.raises(suspopt.InputError, match=r"^text\.yaml:20: wheel\.radius: "):
        suspopt.Mechanism.from_yaml(text, "text.yaml")
    with pytest.raises(suspopt.InputError, match="cannot"):
        suspopt.load(str(tmp_path / "missing.yaml"))


@pytest.mark.parametrize("kwargs, message", [
    ({"travel": (-10, 10, 0)}, "step"),
    ({"travel": (float("nan"), 10, 1)}, "travel"),
    ({"predictor": "newton"}, "unknown predictor 'newton'"),
    ({"tolerance_mm": 0.0}, "tolerance_mm"),
    ({"rack": True}, "steering block"),
])
def test_bad_arguments_raise_input_error(kwargs, message):
    mechanism = suspopt.load(str(EXAMPLES / "paper_3link_rear.yaml"))
    with pytest.raises(suspopt.InputError, match=message):
        mechanism.analyze(**kwargs)


def test_an_incomplete_sweep_raises_or_returns_what_solved(tmp_path):
    mechanism = suspopt.load(str(EXAMPLES / "trailing_arm_rear.yaml"))
    run, cli = cli_columns(tmp_path, EXAMPLES / "trailing_arm_rear.yaml", "--travel", "-400:400:10")
    assert run.returncode == 3
    with pytest.raises(suspopt.SweepError) as raised:
        mechanism.analyze(travel=(-400, 400, 10))
    name, failure = str(raised.value).split(": ", 1)
    assert name == mechanism.name
    assert run.stderr.endswith(f": {failure}\n")
    partial = mechanism.analyze(travel=(-400, 400, 10), allow_incomplete=True, as_frame=False)
    assert partial["travel_mm"][0] == pytest.approx(-390.0)
    assert_same_columns(partial, cli)


def test_the_model_round_trips_and_says_what_it_is():
    mechanism = suspopt.load(str(EXAMPLES / "pushrod_front.yaml"))
    again = suspopt.Mechanism.from_yaml(mechanism.to_yaml())
    assert again.name == mechanism.name
    assert list(again.joints) == list(mechanism.joints)
    for joint, position in mechanism.joints.items():
        np.testing.assert_allclose(again.joints[joint], position, rtol=0, atol=1e-12)
    assert repr(mechanism).startswith(f"<suspopt.Mechanism '{mechanism.name}': ")
    assert mechanism.travel == (-60.0, 60.0, 1.0)
    assert "travel: (from, to, step)" in suspopt.Mechanism.analyze.__doc__
    assert "InputError" in suspopt.load.__doc__
    assert suspopt.__version__.count(".") == 2


def cli_report(tmp_path, command, *args):
    """The --report JSON of `suspopt COMMAND ARGS`."""
    report = tmp_path / f"{command}.json"
    run = subprocess.run([CLI, command, *map(str, args), "--report", str(report), "--quiet"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    return json.loads(report.read_text())


def test_optimize_reports_what_the_command_line_reports(tmp_path):
    mechanism = suspopt.load(str(EXAMPLES / "double_wishbone_front.yaml"))
    result = suspopt.optimize(mechanism, solvers=["ceres"], gradients={"camber": -0.02},
                              free=["track", "wheelbase", "toe"])
    assert result.converged and result.status == "converged" and result.failure == ""
    assert result.deviation < 0.01 * result.initial_deviation
    cli = cli_report(tmp_path, "optimize", EXAMPLES / "double_wishbone_front.yaml", "--gradient",
                     "camber=-0.02", "--free", "track,wheelbase,toe", "--solver", "ceres")
    python = json.loads(result.to_json())
    for key in ("status", "targets", "criteria", "joints", "held"):
        assert python[key] == cli[key], key
    assert python["weighted_rms_deviation"] == pytest.approx(cli["weighted_rms_deviation"],
                                                             rel=1e-12)
    optimized = result.mechanism
    assert isinstance(optimized, suspopt.Mechanism)
    moved = {j: p for j, p in optimized.joints.items()
             if np.abs(p - mechanism.joints[j]).max() > 1e-6}
    assert moved, "the optimisation moved no joint"
    assert "camber" in result.table()


def test_identify_gives_each_coordinate_its_standard_error(tmp_path):
    shifted = EXAMPLES / "identification" / "paper_3link_rear_shifted.yaml"
    curves = EXAMPLES / "identification" / "paper_3link_rear_noisy.csv"
    result = suspopt.identify(suspopt.load(str(shifted)), str(curves), loss="huber",
                              loss_scale=0.2)
    assert result.converged
    assert (result.rank, result.parameter_count) == (11, 11)
    cli = cli_report(tmp_path, "identify", shifted, "--curves", curves, "--loss", "huber",
                     "--loss-scale", "0.2")
    python = json.loads(result.to_json())
    assert python["identification"] == cli["identification"]
    toe = result.joints["toe_link.inner"]
    assert toe["status"] == ["determined"] * 3
    # Known to 0.63 mm in z, to 72 mm along the link (docs/optimisation.md).
    assert toe["standard_error"][2] == pytest.approx(0.63, abs=0.01)
    assert toe["standard_error"][0] == pytest.approx(71.7, abs=0.1)
    assert result.weakest_direction[0][0] == "toe_link.inner.x"


@pytest.mark.parametrize("kwargs, message", [
    ({"solvers": ["nope"]}, "unknown solver 'nope'"),
    ({"solvers": []}, "solvers is empty"),
    ({"solvers": ["ceres", "ceres"]}, "solvers: 'ceres' given twice"),
    ({"starts": -1}, "starts must be in"),
    ({"max_iterations": 0}, "max_iterations must be in"),
    ({"loss": "l1"}, "unknown loss 'l1'"),
    ({"loss_scale": float("nan")}, "loss_scale must be in"),
    ({"gradients": {"toee": 0.1}}, "unknown criterion 'toee'"),
    ({"gradients": {"toe": float("inf")}}, "not finite"),
    ({"free": ["wheelbase", "nothing"]}, "nothing"),
    ({"link_length_mm": (300.0, 100.0)}, "link_length_mm"),
    ({"targets": "missing.csv"}, "missing.csv"),
])
def test_bad_fit_options_raise_input_error(kwargs, message):
    mechanism = suspopt.load(str(EXAMPLES / "double_wishbone_front.yaml"))
    arguments = {"gradients": {"camber": -0.02}, "solvers": ["ceres"], **kwargs}
    with pytest.raises(suspopt.InputError, match=message):
        suspopt.optimize(mechanism, **arguments)


def test_identify_refuses_curves_that_do_not_fit(tmp_path):
    mechanism = suspopt.load(str(EXAMPLES / "paper_3link_rear.yaml"))
    with pytest.raises(suspopt.InputError, match="missing.csv"):
        suspopt.identify(mechanism, str(tmp_path / "missing.csv"))
    bad = tmp_path / "bad.csv"
    bad.write_text("travel_mm,d_toe_deg\n0,0\n1,nan\n")
    with pytest.raises(suspopt.InputError, match=r"bad\.csv: 2 rows where the travel grid"):
        suspopt.identify(mechanism, str(bad))
    with pytest.raises(suspopt.InputError, match="loss_scale must be in"):
        suspopt.identify(mechanism, str(bad), loss="huber", loss_scale=0.0)


# y = 2 exp(-0.5 t) sampled without noise: every solver that applies reaches (2, 0.5) at cost 0.
T = np.linspace(0.0, 4.0, 20)
Y = 2.0 * np.exp(-0.5 * T)


def decay_residuals(x):
    return x[0] * np.exp(-x[1] * T) - Y


def decay_jacobian(x):
    return np.column_stack([np.exp(-x[1] * T), -x[0] * T * np.exp(-x[1] * T)])


def test_a_python_problem_is_solved_by_every_solver_that_takes_it():
    exact = suspopt.Problem("decay", [1.0, 0.1], residuals=decay_residuals,
                            jacobian=decay_jacobian)
    assert (exact.parameter_count, exact.residual_count, exact.has_derivatives) == (2, 20, True)
    solved = []
    for name in suspopt.solver_names():
        result = suspopt.solve(exact, name)
        if result.status == "unsupported":
            continue
        assert result.converged, repr(result)
        np.testing.assert_allclose(result.x, [2.0, 0.5], atol=1e-5, err_msg=name)
        assert result.cost < 1e-10 < result.initial_cost
        assert result.evaluations > 0
        solved.append(name)
    assert {"ceres", "ipopt", "nlopt-slsqp", "nlopt-bobyqa"} <= set(solved), solved
    free = suspopt.Problem("decay", [1.0, 0.1], residuals=decay_residuals)
    assert suspopt.solve(free, "ceres").status == "unsupported"
    assert suspopt.solve(free, "nlopt-bobyqa").converged
    # One parameter, one residual: the Jacobian is (1, 1), not a vector.
    line = suspopt.Problem("line", [3.0], residuals=lambda x: 2.0 * x - 1.0,
                           jacobian=lambda x: np.array([[2.0]]))
    np.testing.assert_allclose(suspopt.solve(line, "ceres").x, [0.5], atol=1e-12)


def test_a_scalar_objective_respects_its_bounds():
    problem = suspopt.Problem("bounded", [0.0, 0.0],
                              objective=lambda x: float((x[0] - 3.0) ** 2 + (x[1] + 1.0) ** 2),
                              gradient=lambda x: np.array([2 * (x[0] - 3.0), 2 * (x[1] + 1.0)]),
                              lower=[-5.0, -5.0], upper=[2.0, 5.0])
    for name in ("ipopt", "nlopt-slsqp", "nlopt-bobyqa"):
        result = suspopt.solve(problem, name)
        assert result.converged, repr(result)
        np.testing.assert_allclose(result.x, [2.0, -1.0], atol=1e-6, err_msg=name)


def test_a_callbacks_error_is_raised_by_solve():
    def broken(x):
        raise KeyError("boom")
    problem = suspopt.Problem("broken", [1.0], objective=lambda x: float(x[0] ** 2),
                              gradient=broken)
    with pytest.raises(KeyError, match="boom"):
        suspopt.solve(problem, "ipopt")
    wrong = suspopt.Problem("shape", [1.0, 0.1], residuals=decay_residuals,
                            jacobian=lambda x: np.zeros((3, 3)))
    with pytest.raises(ValueError, match=r"jacobian\(x\) must return an array of shape \(20, 2\)"):
        suspopt.solve(wrong, "ceres")


@pytest.mark.parametrize("kwargs, message", [
    ({}, "exactly one of residuals= and objective="),
    ({"residuals": decay_residuals, "objective": lambda x: 0.0}, "exactly one"),
    ({"objective": lambda x: 0.0, "jacobian": decay_jacobian}, "jacobian= goes with residuals="),
    ({"residuals": decay_residuals, "lower": [0.0]}, "as many entries as start"),
    ({"residuals": decay_residuals, "lower": [1.0, 1.0], "upper": [0.0, 2.0]}, "at most"),
    ({"residuals": lambda x: np.zeros(0)}, "no residual"),
])
def test_what_makes_no_problem_raises_input_error(kwargs, message):
    with pytest.raises(suspopt.InputError, match=message):
        suspopt.Problem("p", [1.0, 0.1], **kwargs)
    with pytest.raises(suspopt.InputError, match="non-finite"):
        suspopt.Problem("p", [float("nan"), 0.1], residuals=decay_residuals)
    with pytest.raises(suspopt.InputError, match="unknown solver 'newton'"):
        suspopt.solve(suspopt.Problem("p", [1.0, 0.1], residuals=decay_residuals), "newton")


def test_synthesize_reports_what_the_command_line_reports(tmp_path):
    mechanism = suspopt.load(str(EXAMPLES / "paper_3link_rear.yaml"))
    result = suspopt.synthesize(mechanism)
    assert result.converged and result.status == "converged"
    cli = cli_report(tmp_path, "synthesize", EXAMPLES / "paper_3link_rear.yaml")
    python = json.loads(result.to_json())
    for key in ("status", "criteria", "joints", "scale"):
        assert python[key] == cli[key], key
    # The paper's reduction: the toe variation imposed at 5 %, achieved within 0.3 deg.
    toe = result.criteria["toe"]
    assert toe["imposed_max"] == pytest.approx(0.05 * toe["initial_max"], rel=1e-9)
    assert toe["max_deviation"] < 0.3
    assert result.mechanism.name == mechanism.name
    assert "track" in result.table()


def test_pareto_writes_the_command_lines_front(tmp_path):
    mechanism = suspopt.load(str(EXAMPLES / "paper_3link_rear.yaml"))
    options = {"objectives": ["toe", "camber"], "population": 16, "generations": 5,
               "polish": "none", "seed": 3}
    result = suspopt.pareto(mechanism, **options)
    assert result.names == ["rms_toe", "rms_camber"]
    assert result.front.shape == (len(result.designs), 2) and len(result.designs) > 1
    assert np.all(np.diff(result.front[:, 0]) >= 0)  # sorted by the first objective
    assert result.hypervolume > 0
    out = tmp_path / "front"
    run = subprocess.run([CLI, "pareto", str(EXAMPLES / "paper_3link_rear.yaml"), "--objectives",
                          "toe,camber", "--population", "16", "--generations", "5", "--polish",
                          "none", "--seed", "3", "--threads", "1", "--out", str(out), "--quiet"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert result.front_csv() == (out / "front.csv").read_text()


@pytest.mark.parametrize("call, kwargs, message", [
    ("pareto", {"population": 7}, "multiple of 4"),
    ("pareto", {"generations": -1}, "generations"),
    ("pareto", {"polish": "x"}, "unknown solver 'x'"),
    ("pareto", {"polish_iterations": 0}, "polish_iterations must be in"),
    ("pareto", {"generations": -1}, "^generations must be in"),
    ("pareto", {"objectives": ["toe", "toe"]}, "objectives: 'toe' given twice"),
    ("pareto", {"free": ["toe", "toe"]}, "free: 'toe' given twice"),
    ("pareto", {"reference": [float("nan"), 1.0]}, "reference"),
    ("pareto", {"objectives": ["toe"]}, "at least two objectives"),
    ("pareto", {"objectives": ["toe", "nope"]}, "unknown criterion 'nope'"),
    ("pareto", {"threads": 0}, "threads"),
    ("pareto", {"measure": "mean"}, "unknown measure 'mean'"),
    ("synthesize", {"solver": "x"}, "unknown solver 'x'"),
    ("synthesize", {"scale": (0.5, 0.5, 2.0, 0.1)}, "scale coefficient"),
    ("synthesize", {"max_move_mm": 0.0}, "max_move_mm"),
])
def test_bad_study_options_raise_input_error(call, kwargs, message):
    mechanism = suspopt.load(str(EXAMPLES / "paper_3link_rear.yaml"))
    if call == "pareto":
        kwargs = {"objectives": ["toe", "camber"], "population": 8, "generations": 1,
                  "polish": "none", **kwargs}
    with pytest.raises(suspopt.InputError, match=message):
        getattr(suspopt, call)(mechanism, **kwargs)


def test_the_plotting_example_runs_headless(tmp_path):
    figure = tmp_path / "optimized.png"
    env = {**os.environ, "MPLBACKEND": "Agg"}
    env.pop("DISPLAY", None)
    run = subprocess.run(["/usr/bin/python3", str(EXAMPLES / "python" / "optimize_and_plot.py"),
                          str(EXAMPLES / "double_wishbone_front.yaml"), str(figure)],
                         capture_output=True, text=True, env=env, cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    before, after = map(float, run.stdout.split("deviation ")[1].split(" (")[0].split(" -> "))
    assert after < 0.2 * before
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and figure.stat().st_size > 20000
    bad = subprocess.run(["/usr/bin/python3", str(EXAMPLES / "python" / "optimize_and_plot.py"),
                          str(tmp_path / "missing.yaml"), str(figure)],
                         capture_output=True, text=True, env=env)
    assert bad.returncode == 1
    assert bad.stderr.startswith("optimize_and_plot.py: ") and bad.stderr.count("\n") == 1


def test_python_problems_run_as_a_custom_suite(tmp_path):
    near = suspopt.Problem("decay", [1.0, 0.1], residuals=decay_residuals,
                           jacobian=decay_jacobian)
    far = suspopt.Problem("decay-far", [5.0, 2.0], residuals=decay_residuals,
                          jacobian=decay_jacobian)
    free = suspopt.Problem("decay-free", [1.0, 0.1], residuals=decay_residuals)
    solvers = ["ceres", "nlopt-bobyqa", "nlopt-slsqp"]
    result = suspopt.bench([near, far, free], solvers, best_costs=[0.0, 0.0, 0.0], repeat=2,
                           suite="decays", out=str(tmp_path / "study"))
    records = {(r["problem"], r["solver"]): r for r in result.records}
    assert len(records) == 9
    assert records[("decay-free", "ceres")]["status"] == "unsupported"
    for (problem, solver), record in records.items():
        if record["status"] == "unsupported":
            continue
        assert record["suite"] == "decays" and record["solved"], (problem, solver, record)
        assert record["quality"]["f_error"] < 1e-10
        np.testing.assert_allclose(record["x"], [2.0, 0.5], atol=1e-5)
        assert len(record["time_s"]["samples"]) == 2
    study = json.loads((tmp_path / "study" / "results.json").read_text())
    assert len(study["runs"]) == 9
    table = result.table()
    assert "decays" in table and "nlopt-bobyqa" in table
    # The quality column: the largest |f - f*| of each solver's runs, each below 1e-10.
    rows = [line for line in table.splitlines() if line.startswith("decays")]
    assert len(rows) == 3
    for row in rows:
        assert "max |f − f*| " in row, row
        assert float(row.split("max |f − f*| ")[1].split()[0]) < 1e-10, row
    assert (tmp_path / "study" / "summary.md").exists()


def test_bench_refuses_what_is_no_study():
    problem = suspopt.Problem("decay", [1.0, 0.1], residuals=decay_residuals)
    for kwargs, message in [({"problems": []}, "at least one problem"),
                            ({"best_costs": [0.0, 1.0]}, "1 values expected"),
                            ({"suite": "a b"}, "suite"),
                            ({"repeat": 0}, "repeat"),
                            ({"solvers": ["newton"]}, "unknown solver 'newton'")]:
        arguments = {"problems": [problem], **kwargs}
        with pytest.raises(suspopt.InputError, match=message):
            suspopt.bench(**arguments)

    def broken(x):
        raise ZeroDivisionError("in the residuals")
    with pytest.raises(ZeroDivisionError, match="in the residuals"):
        suspopt.bench([suspopt.Problem("broken", [1.0], residuals=lambda x: x * 1.0,
                                       jacobian=lambda x: broken(x))], ["ceres"])


def test_analyze_gives_a_data_frame_where_pandas_imports():
    pandas = pytest.importorskip("pandas")
    mechanism = suspopt.load(str(EXAMPLES / "paper_3link_rear.yaml"))
    frame = mechanism.analyze()
    assert isinstance(frame, pandas.DataFrame)
    columns = mechanism.analyze(as_frame=False)
    assert list(frame.columns) == list(columns)
    np.testing.assert_array_equal(frame["d_camber_deg"].to_numpy(), columns["d_camber_deg"])
    assert isinstance(mechanism.analyze(as_frame=True), pandas.DataFrame)


def test_the_mirrored_corner_has_the_same_per_side_curves():
    mechanism = suspopt.load(str(EXAMPLES / "double_wishbone_front.yaml"))
    mirrored = mechanism.mirrored()
    for joint, position in mechanism.joints.items():
        np.testing.assert_array_equal(mirrored.joints[joint], position * [1.0, -1.0, 1.0])
    a, b = mechanism.analyze(as_frame=False), mirrored.analyze(as_frame=False)
    for name in ("d_toe_deg", "d_camber_deg", "d_track_mm", "caster_deg", "kpi_deg"):
        np.testing.assert_allclose(b[name], a[name], rtol=0, atol=1e-9, err_msg=name)
    np.testing.assert_allclose(b["wheel_center_y_mm"], -a["wheel_center_y_mm"], atol=1e-9)


def test_an_axle_optimised_for_a_motion_ratio_reads_it_back(tmp_path):
    result = suspopt.optimize_axle(
        str(EXAMPLES / "pushrod_axle.yaml"),
        targets=["bump:coilover_motion_ratio_left=-0.6"], vary=["rockers"],
        bump=(-40.0, 40.0, 10.0))
    assert result.converged, result.failure
    assert result.deviation < 1e-2 * result.initial_deviation
    ratio = result.axle.analyze("bump", travel=(-40.0, 40.0, 10.0), as_frame=False)
    np.testing.assert_allclose(ratio["coilover_motion_ratio_left"], -0.6, atol=2e-3)
    np.testing.assert_allclose(ratio["coilover_motion_ratio_right"], -0.6, atol=2e-3)
    result.write(str(tmp_path / "axle.yaml"))
    again = suspopt.load_axle(str(tmp_path / "axle.yaml")).analyze(
        "bump", travel=(-40.0, 40.0, 10.0), as_frame=False)
    np.testing.assert_allclose(again["coilover_motion_ratio_left"],
                               ratio["coilover_motion_ratio_left"], atol=1e-9)
    assert json.loads(result.to_json())["status"] == "converged"
    assert "bump:coilover_motion_ratio_left" in result.table()
    with pytest.raises(suspopt.InputError, match="no SWEEP:COLUMN="):
        suspopt.optimize_axle(str(EXAMPLES / "pushrod_axle.yaml"), targets=["ratio"])
    with pytest.raises(suspopt.InputError, match="unknown group"):
        suspopt.optimize_axle(str(EXAMPLES / "pushrod_axle.yaml"),
                              targets=["bump:toe_deg_left=0"], vary=["wishbones"])


def test_an_axle_rolls_by_the_angle_asked_with_both_sides_columns():
    axle = suspopt.load_axle(str(EXAMPLES / "pushrod_axle.yaml"))
    assert axle.mirrored and axle.has_steering
    rolled = axle.analyze("roll", roll=(-2.0, 2.0, 1.0), as_frame=False)
    np.testing.assert_allclose(rolled["roll_deg"], [-2.0, -1.0, 0.0, 1.0, 2.0], atol=1e-9)
    np.testing.assert_allclose(rolled["heave_mm"], 0.0, atol=1e-8)
    # The mirrored axle's sides: the right's camber at +φ is the left's at −φ.
    np.testing.assert_allclose(rolled["camber_deg_right"], rolled["camber_deg_left"][::-1],
                               atol=1e-9)
    assert rolled["roll_stiffness_nm_per_deg"][2] > 0.0
    with pytest.raises(suspopt.InputError, match="roll gives the angles"):
        axle.analyze("bump", roll=(-1.0, 1.0, 1.0))
    with pytest.raises(suspopt.SweepError, match="corner"):
        axle.analyze("roll", travel=(-400.0, 400.0, 10.0))
    with pytest.raises(suspopt.InputError, match="no axle block"):
        suspopt.load_axle(str(EXAMPLES / "pushrod_front.yaml"))


# --- Hostile calls (docs/robustness.md "The Python module") ------------------------------------

@pytest.mark.parametrize("kwargs, message", [
    ({"targets": ["bump:toe_deg_left=0"], "solvers": []}, "solvers is empty"),
    ({"targets": ["bump:toe_deg_left=0"], "solvers": ["ceres", "ceres"]},
     "solvers: 'ceres' given twice"),
    ({"targets": ["bump:toe_deg_left=0", "bump:toe_deg_left=0"]},
     "targets: 'bump:toe_deg_left=0' given twice"),
    ({"targets": ["bump:toe_deg_left=0"], "vary": ["joints", "joints"]},
     "vary: 'joints' given twice"),
    ({"targets": ["bump:toe_deg_left=0"], "max_iterations": 0}, "max_iterations must be in"),
    ({}, "give targets= or curves="),
    ({"targets": ["bump:camber_deg_left=2"], "vary": ["rockers"]},
     "no point of the groups varied"),
])
def test_bad_axle_options_raise_input_error(kwargs, message):
    with pytest.raises(suspopt.InputError, match=message):
        suspopt.optimize_axle(str(EXAMPLES / "pushrod_axle.yaml"), **kwargs)


@pytest.mark.parametrize("call", [
    lambda: suspopt.load("a.yaml\0.csv"),
    lambda: suspopt.load_axle(str(EXAMPLES / "pushrod_axle.yaml") + "\0x"),
    lambda: suspopt.optimize_axle(str(EXAMPLES / "pushrod_axle.yaml"), curves=["m.csv\0"]),
    lambda: suspopt.load_axle(str(EXAMPLES / "pushrod_axle.yaml")).analyze("m.csv\0.csv"),
    lambda: suspopt.identify(suspopt.load(str(EXAMPLES / "paper_3link_rear.yaml")), "c\0.csv"),
])
def test_a_path_with_a_nul_byte_is_refused_as_open_refuses_it(call):
    with pytest.raises(ValueError, match="^embedded null byte$"):
        call()


def test_arguments_of_the_wrong_type_raise_type_error_naming_them():
    mechanism = suspopt.load(str(EXAMPLES / "pushrod_front.yaml"))
    with pytest.raises(TypeError, match="rack must be None, True, False or"):
        mechanism.analyze(rack=1)
    problem = suspopt.Problem("text", [1.0], objective=lambda x: "x")
    with pytest.raises(TypeError, match=r"objective\(x\) must return a number, not str"):
        suspopt.solve(problem, "nlopt-bobyqa")


def test_a_mechanism_text_has_the_file_readers_size_limit():
    with pytest.raises(suspopt.InputError, match="larger than 16 MiB"):
        suspopt.Mechanism.from_yaml("#" * (17 << 20), "big")


def test_a_problem_is_solved_by_one_thread_at_a_time():
    started, done = threading.Event(), threading.Event()

    def slow(x):
        started.set()
        done.wait(10)
        return x - 1.0

    problem = suspopt.Problem("slow", [0.0], residuals=slow, jacobian=lambda x: np.eye(1))
    errors = []
    solver = threading.Thread(target=lambda: suspopt.solve(problem, "ceres"))
    solver.start()
    assert started.wait(10)
    try:
        suspopt.solve(problem, "ceres")
    except suspopt.InputError as error:
        errors.append(str(error))
    done.set()
    solver.join()
    assert errors == ["problem 'slow' is being solved by another thread: give each thread its "
                      "own Problem"]


def interrupt_after(seconds):
    """Sends this process SIGINT after `seconds`; returns the time it was sent (a list)."""
    sent = []

    def send():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    threading.Timer(seconds, send).start()
    return sent


def test_ctrl_c_stops_a_pareto_front_within_a_second():
    mechanism = suspopt.load(str(EXAMPLES / "paper_3link_rear.yaml"))
    sent = interrupt_after(0.5)
    with pytest.raises(KeyboardInterrupt):
        suspopt.pareto(mechanism, objectives=["toe", "camber"], population=64,
                       generations=1000000, polish="none")
    assert time.monotonic() - sent[0] < 1.0


def test_ctrl_c_stops_a_solve_of_a_python_problem_at_once():
    calls, sent = [], []

    def residuals(x):
        calls.append(time.monotonic())
        time.sleep(0.002)
        return np.array([np.sin(x[0]) + 2.0, x[1] - 3.0])

    problem = suspopt.Problem("endless", [0.0, 0.0], residuals=residuals)
    sent = interrupt_after(0.3)
    with pytest.raises(KeyboardInterrupt):
        suspopt.bench([problem], ["nlopt-bobyqa"], time_limit_s=60.0, repeat=1000)
    assert time.monotonic() - sent[0] < 1.0
    assert sum(1 for t in calls if t > sent[0]) <= 1


def test_a_keyboard_interrupt_in_a_callback_stops_the_solve():
    calls = []

    def residuals(x):
        calls.append(1)
        if len(calls) == 5:
            raise KeyboardInterrupt
        return np.array([x[0] ** 2 + 1.0, x[1] - 3.0])

    problem = suspopt.Problem("stop", [2.0, 0.0], residuals=residuals,
                              jacobian=lambda x: np.array([[2.0 * x[0], 0.0], [0.0, 1.0]]))
    with pytest.raises(KeyboardInterrupt):
        suspopt.solve(problem, "ceres")
    assert len(calls) == 5
    # The next call is not interrupted.
    assert suspopt.solve(suspopt.Problem("fine", [1.0, 0.1], residuals=decay_residuals,
                                         jacobian=decay_jacobian), "ceres").converged
