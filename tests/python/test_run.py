"""protean.run: the command line's run, its arrays, and bad input."""
import csv
import math
import os
import signal
import subprocess
import threading
import time

import numpy as np
import pytest

import protean

QUICK = {"mission.laps": 1, "output.render": False}


def read_csv_by_hand(path):
    """The file through Python's csv module: a reader independent of the module's own."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return header, [[row[i] for row in body] for i in range(len(header))]


def assert_columns_equal(arrays, path):
    header, columns = read_csv_by_hand(path)
    assert list(arrays) == header
    for name, cells in zip(header, columns):
        values = arrays[name]
        assert len(values) == len(cells), name
        if values.dtype.kind == "U":
            assert list(values) == cells, name
            continue
        assert values.dtype == np.float64, name
        expected = np.array([float(c) if c != "" else math.nan for c in cells])
        np.testing.assert_array_equal(values, expected, err_msg=name)


def test_a_runs_arrays_equal_its_csv_files(world, tmp_path):
    run = protean.run(world("paper_obstacles.yaml"), out=tmp_path / "run", set={**QUICK, "duration_s": 120})
    assert run.status == "duration_reached"
    assert run.summary["status"] == run.status
    assert len(run.trajectory["t_s"]) == 120 * 20  # 20 rows a second
    assert run.trajectory["mode"].dtype.kind == "U"
    assert_columns_equal(run.trajectory, tmp_path / "run" / "trajectory.csv")
    assert_columns_equal(run.ftos, tmp_path / "run" / "ftos.csv")
    assert_columns_equal(run.laps, tmp_path / "run" / "laps.csv")
    assert len(run.ftos["index"]) > 0
    # The same files as the command line writes, its FTO-free baseline among them.
    for name in ["scenario.yaml", "summary.json", "trajectory.csv", "laps.csv", "ftos.csv", "baseline/summary.json"]:
        assert (tmp_path / "run" / name).exists(), name
    # A folder read back later gives the same arrays.
    again = protean.load(tmp_path / "run")
    for name, values in run.trajectory.items():
        np.testing.assert_array_equal(again.trajectory[name], values, err_msg=name)


def test_a_run_without_out_lives_in_a_temporary_folder_and_draws_its_image(world):
    run = protean.run(world("paper_empty.yaml"), set={"mission.laps": 1, "fto.enabled": False})
    assert run.status == "completed"
    assert os.path.exists(os.path.join(run.out, "trajectory.png"))
    folder = run.out
    del run
    assert not os.path.exists(folder)


def test_a_bad_scenario_raises_with_file_line_column_and_key_and_writes_nothing(tmp_path):
    bad = os.path.join(os.path.dirname(__file__), "..", "data", "bad", "negative_rate.yaml")
    out = tmp_path / "never"
    with pytest.raises(protean.ScenarioError) as caught:
        protean.run(bad, out=out)
    error = caught.value
    assert (error.line, error.column, error.key) == (3, 15, "physics.physics_hz")
    assert error.file.endswith("negative_rate.yaml")
    assert "negative_rate.yaml:3:15" in str(error) and "physics.physics_hz" in str(error)
    assert not out.exists()


def test_a_bad_override_raises_naming_the_key(world, tmp_path):
    with pytest.raises(protean.ScenarioError) as caught:
        protean.run(world("paper_empty.yaml"), out=tmp_path / "never", set={"sensor.rate_hz": 7})
    assert caught.value.key == "sensor.rate_hz"
    assert "--set sensor.rate_hz=7" in caught.value.file
    assert not (tmp_path / "never").exists()


def test_a_folder_holding_a_run_is_kept_unless_overwrite(world, tmp_path):
    settings = {**QUICK, "duration_s": 5, "fto.enabled": False}
    protean.run(world("paper_empty.yaml"), out=tmp_path / "run", set=settings)
    with pytest.raises(FileExistsError):
        protean.run(world("paper_empty.yaml"), out=tmp_path / "run", set=settings)
    again = protean.run(world("paper_empty.yaml"), out=tmp_path / "run", set=settings, overwrite=True)
    assert again.status == "duration_reached"


def test_the_gil_is_released_while_bullet_steps(world, tmp_path):
    done = {}

    def simulate():
        # Four laps: about 0.7 s here, so that the bound below says something (one lap
        # of paper_empty takes under 0.2 s since the caster joined the chassis).
        done["run"] = protean.run(world("paper_empty.yaml"), out=tmp_path / "run",
                                  set={**QUICK, "mission.laps": 4, "fto.enabled": False})

    worker = threading.Thread(target=simulate)
    ticks = 0
    start = time.perf_counter()
    worker.start()
    while worker.is_alive():
        ticks += 1
        time.sleep(0.001)
    elapsed = time.perf_counter() - start
    assert done["run"].status == "completed"
    # Held through the run, the GIL would have let this loop tick a few times at most
    # (before the run takes it); released, it ticks every millisecond or few (the bound
    # leaves room for a machine whose other core is busy).
    assert elapsed > 0.2
    assert ticks >= 50 and ticks > 0.05 * elapsed / 0.001


def test_ctrl_c_stops_the_run_keeps_its_files_and_raises_keyboard_interrupt(world, tmp_path):
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    timer = threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT))
    try:
        timer.start()
        start = time.perf_counter()
        with pytest.raises(KeyboardInterrupt):
            protean.run(world("paper_empty.yaml"), out=tmp_path / "run", set={"mission.laps": 40, "output.render": False})
        assert time.perf_counter() - start < 5.0  # 40 laps take over 10 s
    finally:
        timer.cancel()
        signal.signal(signal.SIGINT, previous)
    assert protean.load(tmp_path / "run").status == "interrupted"


def test_a_folder_another_process_is_writing_is_refused(world, tmp_path):
    program = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(protean.__file__)))),
                           "bin", "protean")
    out = tmp_path / "busy"
    writer = subprocess.Popen([program, "run", world("paper_empty.yaml"), "--quiet", "--no-render", "--laps", "40",
                               "--out", str(out)])
    try:
        for _ in range(500):
            if protean._core.folder_writer(str(out)) == writer.pid:
                break
            time.sleep(0.01)
        with pytest.raises(FileExistsError, match=f"being written by process {writer.pid}"):
            protean.run(world("paper_empty.yaml"), out=out, overwrite=True, set=QUICK)
    finally:
        writer.kill()
        writer.wait()


def test_progress_is_reported_while_the_run_steps_and_raising_in_it_stops_the_run(world, tmp_path):
    seen = []
    run = protean.run(world("paper_empty.yaml"), out=tmp_path / "run", set={**QUICK, "fto.enabled": False},
                      progress=lambda fraction, t_s, laps: seen.append((fraction, t_s, laps)))
    assert run.status == "completed"
    assert len(seen) >= 8  # every 2400 physics steps (20 s at paper_empty.yaml's 120 Hz) of a 160 s lap
    assert [t for _, t, _ in seen] == sorted(t for _, t, _ in seen)
    assert all(0.0 <= f <= 1.0 for f, _, _ in seen)

    def impatient(fraction, t_s, laps):
        if t_s > 30:
            raise TimeoutError("enough")

    with pytest.raises(TimeoutError, match="enough"):
        protean.run(world("paper_empty.yaml"), out=tmp_path / "stopped", set=QUICK, progress=impatient)
    assert protean.load(tmp_path / "stopped").status == "interrupted"
