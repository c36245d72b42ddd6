"""protean from Python: run, step and analyse patrol simulations, with numpy arrays.

    import protean
    run = protean.run("worlds/paper_empty.yaml", set={"mission.laps": 1})
    run.status, run.summary["metrics"]["rmsd_m"], run.trajectory["x_m"]

A run here is the run `protean run` makes (the same files in its folder). See
docs/python.md.
"""

import json
import math
import os
import shutil
import subprocess
import tempfile

import sys

from . import _build_info


def _unusable(what, fix):
    """An ImportError that names the interpreter the module was built for, the one
    running, and what to do."""
    running = f"{sys.executable} (Python {sys.version_info.major}.{sys.version_info.minor})"
    built = f"{_build_info.PYTHON_EXECUTABLE} (Python {_build_info.PYTHON_VERSION})"
    return ImportError(f"protean cannot be imported here: {what}. It was built for {built}; this is {running}. {fix}")


try:
    import numpy  # noqa: F401  (the compiled part hands back numpy arrays)
except ModuleNotFoundError as _e:
    raise _unusable("numpy is missing",
                    f"Run it with {_build_info.PYTHON_EXECUTABLE}, or install numpy for this interpreter "
                    "(apt-get install python3-numpy, or pip install numpy in a virtual environment).") from _e

try:
    from . import _core
except ImportError as _e:
    raise _unusable(f"its compiled part (_core{_build_info.MODULE_SUFFIX}) does not load ({_e})",
                    f"Run it with {_build_info.PYTHON_EXECUTABLE}, or build it for this one: "
                    f"cmake -S . -B build -DPython3_EXECUTABLE={sys.executable} && cmake --build build "
                    "(or pip install . with this interpreter).") from _e

from ._core import Pose, Scan
from ._plots import run_figure as _run_figure, sweep_figure as _sweep_figure
from ._program import program as _program

__all__ = ["ScenarioError", "Run", "Team", "Sweep", "Simulation", "run", "run_team", "load", "sweep", "Pose", "Scan"]


class ScenarioError(ValueError):
    """Bad input (a scenario, a --set value, a URDF or mesh): nothing was written.

    file, line and column say where (line and column 0 when unknown; file is
    "--set key=value" for an override), key is the key path ("sensor.rate_hz")."""

    def __init__(self, message, file="", line=0, column=0, key=""):
        super().__init__(message)
        self.file = file
        self.line = line
        self.column = column
        self.key = key


def _yaml_value(value):
    """A Python value as the YAML text --set takes."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {_yaml_value(v)}" for k, v in value.items()) + "}"
    if hasattr(value, "tolist"):  # numpy scalars and arrays
        return _yaml_value(value.tolist())
    return str(value)


def _overrides(set):
    if set is None:
        return []
    if not isinstance(set, dict):
        raise TypeError("set: a dict of key paths to values, e.g. {'mission.laps': 2}")
    return [f"{key}={_yaml_value(value)}" for key, value in set.items()]


def _check_folder(out, overwrite):
    """Refuses a folder that holds files (a run or anything else) unless overwrite, and
    one that a run (of this module or of protean run) is writing."""
    writer = _core.folder_writer(out) if os.path.isdir(out) else None
    if writer is not None:
        raise FileExistsError(f"{out} is being written by process {writer}")
    if os.path.isdir(out) and [name for name in os.listdir(out) if name != ".protean.lock"]:
        if not overwrite:
            raise FileExistsError(f"{out} is not empty; pass overwrite=True to replace the run in it")
        if not os.path.exists(os.path.join(out, "scenario.yaml")):
            raise FileExistsError(f"{out} holds files that are not a run's; choose another folder")
        shutil.rmtree(out)


class Run:
    """A finished run: status, message and summary (summary.json as a dict), and
    trajectory, ftos and laps as dicts of column name to numpy arrays (float64; str for
    text columns), the columns of trajectory.csv, ftos.csv and laps.csv."""

    def __init__(self, out, trajectory=None, keep=None):
        self.out = out
        self._tables = {} if trajectory is None else {"trajectory": trajectory}
        self._keep = keep  # a temporary folder lives as long as its Run
        with open(os.path.join(out, "summary.json")) as f:
            self.summary = json.load(f)
        self.status = self.summary["status"]
        self.message = self.summary.get("message", "")

    def _table(self, name):
        if name not in self._tables:
            self._tables[name] = _core.read_csv(os.path.join(self.out, name + ".csv"))
        return self._tables[name]

    @property
    def trajectory(self):
        """trajectory.csv: dict of column name (t_s, x_m, y_m, yaw_rad, ...) to numpy array."""
        return self._table("trajectory")

    @property
    def ftos(self):
        """ftos.csv: every FTO that appeared (t_s, t_a, tau_s, side, x1_m ...), column to array."""
        return self._table("ftos")

    @property
    def laps(self):
        """laps.csv: lap, start_s, end_s, duration_s, crossing_m, column to array."""
        return self._table("laps")

    def plot(self, laps=None, ax=None):
        """The run seen from above as a matplotlib Figure: workspace, obstacles, contour,
        FTOs and laps (all, or the lap numbers in `laps`), drawn from the data
        trajectory.png is drawn from. `ax`: draw into these axes instead of a new figure."""
        return _run_figure(_core.plot_data(self.out), laps, ax)

    @property
    def baseline(self):
        """The FTO-free baseline run (a Run), or None when the run has none."""
        folder = os.path.join(self.out, "baseline")
        return load(folder) if os.path.exists(os.path.join(folder, "summary.json")) else None

    def __repr__(self):
        return f"Run(status={self.status!r}, out={self.out!r})"


class Team:
    """A team's run folder (team.size robots, or a team of one): status, message and
    summary (team.json as a dict: the team's status, collisions, its figures under
    "metrics" and, for an agmon team, "agmon"), and robots, each robot's folder as a Run:
    robots[k].trajectory, .ftos and .laps are dicts of column name to numpy arrays."""

    def __init__(self, out, keep=None):
        self.out = out
        self._keep = keep  # a temporary folder lives as long as its Team
        with open(os.path.join(out, "team.json")) as f:
            self.summary = json.load(f)
        self.status = self.summary["status"]
        self.message = self.summary.get("message", "")
        self.robots = [Run(os.path.join(out, robot["folder"])) for robot in self.summary["robots"]]

    @property
    def metrics(self):
        """team.json's figures: laps, idleness, and for each intruder time the lowest
        random-start and full-knowledge PPD of any section (docs/metrics.md)."""
        return self.summary.get("metrics", {})

    def __repr__(self):
        return f"Team(status={self.status!r}, robots={len(self.robots)}, out={self.out!r})"


def _run_program(command, source, made, what):
    """Runs the protean program: ScenarioError for its bad-input exit (2, nothing written,
    `source` the file it names), RuntimeError when it did not write `made`."""
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode == 2:
        raise ScenarioError(done.stderr.strip().removeprefix("protean: "), os.fspath(source))
    if not os.path.exists(made):
        raise RuntimeError(f"{what} failed (exit {done.returncode}): {done.stderr.strip()}")


def _folder(out, overwrite, prefix):
    """The run folder to write, and the temporary folder holding it when out is None."""
    if out is None:
        keep = tempfile.TemporaryDirectory(prefix=prefix)
        return os.path.join(keep.name, "run"), keep
    out = os.fspath(out)
    _check_folder(out, overwrite)
    return out, None


def run(scenario_path, out=None, set=None, avoider=None, overwrite=False, progress=None):
    """Runs a scenario to its end as `protean run` does and returns the Run.

    out: the run folder (a temporary one, removed with the Run, when None); set: key
    paths to values, as --set; avoider: a function f(pose, scan, goal, t_s) returning
    (v_mps, omega_radps) or (v_mps, omega_radps, mode), called at the control rate in
    place of controller.avoider; progress: a function p(fraction, t_s, laps) called now
    and then while the run steps (fraction of the laps or duration done). Raises
    ScenarioError for bad input (nothing written)."""
    overrides = _overrides(set)
    out, keep = _folder(out, overwrite, "protean-run-")
    stepped = _core.SteppedRun(os.fspath(scenario_path), overrides, out, avoider, progress)
    stepped.step(math.inf)
    return Run(out, stepped.finish(), keep)


def run_team(scenario_path, out=None, set=None, overwrite=False):
    """Runs a scenario as a team (team.size robots; a team of one when it is 1) with the
    protean program, as `protean run --team` does, and returns its Team.

    out: the team's folder (a temporary one, removed with the Team, when None); set: key
    paths to values, as --set. Raises ScenarioError for bad input (nothing written) and
    RuntimeError when the run writes no team.json."""
    keep = None
    if out is None:
        keep = tempfile.TemporaryDirectory(prefix="protean-team-")
        out = os.path.join(keep.name, "team")
    out = os.fspath(out)
    command = [_program(), "run", os.fspath(scenario_path), "--team", "--out", out, "--quiet", "--no-render"]
    for override in _overrides(set):
        command += ["--set", override]
    if overwrite:
        command.append("--overwrite")
    _run_program(command, scenario_path, os.path.join(out, "team.json"), "protean run --team")
    return Team(out, keep)


def load(run_folder):
    """A run folder written earlier (by protean run, a sweep or this module) as a Run, or
    a team's folder (it holds team.json) as a Team."""
    folder = os.fspath(run_folder)
    if os.path.exists(os.path.join(folder, "team.json")):
        return Team(folder)
    return Run(folder)


class Simulation:
    """A run stepped by hand: step(seconds), then pose, scan (after FTO injection, as the
    avoider sees it), t_s and finished; summary() once it has finished (or stop() to end
    it where it is). The files go to out (a temporary folder when None)."""

    def __init__(self, scenario_path, set=None, out=None, avoider=None, overwrite=False):
        overrides = _overrides(set)
        self.out, self._keep = _folder(out, overwrite, "protean-sim-")
        self._run = _core.SteppedRun(os.fspath(scenario_path), overrides, self.out, avoider)
        self._result = None

    def step(self, seconds):
        """Advances the simulation by `seconds` (or to the run's end); True while it goes on."""
        return self._run.step(seconds)

    @property
    def pose(self):
        """The robot's Pose now (x_m, y_m, yaw_rad)."""
        return self._run.pose

    @property
    def scan(self):
        """The last Scan, after FTO injection: what the avoider saw (angle_rad, range_m: numpy)."""
        return self._run.scan

    @property
    def t_s(self):
        """Simulated time now (s)."""
        return self._run.t_s

    @property
    def finished(self):
        """Whether the run has ended (its laps done, duration reached, or stopped)."""
        return self._run.finished

    def stop(self):
        """Ends the run where it is (status interrupted) and writes its files; returns the Run."""
        return self._finish()

    def summary(self):
        """summary.json of the finished run, as a dict."""
        if not self._run.finished:
            raise RuntimeError(f"the run has not finished (t = {self.t_s:.2f} s): step on, or stop() it")
        return self._finish().summary

    def _finish(self):
        if self._result is None:
            self._result = Run(self.out, self._run.finish(), self._keep)
        return self._result


class Sweep(dict):
    """sweep.csv of a sweep folder as a dict of column name to numpy arrays (one row per
    run), with `out` (the folder), `means` (sweep_means.csv: each setting's mean and
    `_std` over its seeds) and `parameters` (the swept keys)."""

    def __init__(self, out):
        out = os.fspath(out)
        super().__init__(_core.read_csv(os.path.join(out, "sweep.csv")))
        self.out = out
        self.means = _core.read_csv(os.path.join(out, "sweep_means.csv"))
        with open(os.path.join(out, "sweep.json")) as f:
            self.parameters = [p["key"] for p in json.load(f)["parameters"]]

    def plot(self, x, y, ax=None):
        """`y` (a column, e.g. "metrics.rmsd_m") against `x` (a numeric parameter, or a
        column such as "metrics.mtbfto_measured_s") as a matplotlib Figure: each
        setting's mean over its seeds with its standard deviation, a line per setting of
        the other parameters."""
        return _sweep_figure(self.means, self.parameters, x, y, ax)


def sweep(sweep_path, out, jobs=None):
    """Runs a sweep file (protean sweep) into `out` and returns its Sweep (sweep.csv as a
    dict of column name to numpy arrays, one row per run). Run again on the same folder,
    it resumes (runs already done are not run again). Raises ScenarioError for a bad
    sweep file, RuntimeError when the sweep fails."""
    command = [_program(), "sweep", os.fspath(sweep_path), "--out", os.fspath(out), "--quiet"]
    if jobs is not None:
        command += ["--jobs", str(int(jobs))]
    _run_program(command, sweep_path, os.path.join(os.fspath(out), "sweep.csv"), "protean sweep")
    return Sweep(out)
