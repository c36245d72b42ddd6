"""protean.Simulation (stepping by hand) and protean.sweep."""
import os

import numpy as np
import pytest

import protean

SETTINGS = {"duration_s": 30, "output.render": False, "metrics.compare_with_fto_free": False}


def test_a_stepped_simulation_is_the_run_protean_run_makes(world, tmp_path):
    sim = protean.Simulation(world("paper_obstacles.yaml"), set=SETTINGS, out=tmp_path / "stepped")
    assert sim.t_s == 0.0 and not sim.finished
    poses = []
    while sim.step(1.5):
        poses.append((sim.t_s, sim.pose.x_m, sim.pose.y_m))
        assert sim.scan.range_m.shape == sim.scan.angle_rad.shape == (72,)
    assert sim.finished
    assert poses[0][0] == pytest.approx(1.5)
    assert np.hypot(poses[-1][1] - poses[0][1], poses[-1][2] - poses[0][2]) > 1.0  # it drove
    summary = sim.summary()
    assert summary["status"] == "duration_reached"
    whole = protean.run(world("paper_obstacles.yaml"), out=tmp_path / "whole", set=SETTINGS)
    for name in ["trajectory.csv", "ftos.csv", "laps.csv"]:
        assert (tmp_path / "stepped" / name).read_bytes() == (tmp_path / "whole" / name).read_bytes(), name


def test_summary_before_the_end_says_so_and_stop_ends_the_run_where_it_is(world, tmp_path):
    sim = protean.Simulation(world("paper_empty.yaml"), set=SETTINGS, out=tmp_path / "run")
    sim.step(2.0)
    with pytest.raises(RuntimeError, match="has not finished"):
        sim.summary()
    run = sim.stop()
    assert run.status == "interrupted" and "t = 2" in run.message
    assert run.summary["sim_time_s"] == pytest.approx(2.0)
    assert len(run.trajectory["t_s"]) == 40


def test_a_sweep_returns_its_table(world, tmp_path):
    table = protean.sweep(os.path.join(world("sweeps"), "slip_reference.yaml"), tmp_path / "sweep", jobs=2)
    assert len(table["run"]) == 4
    assert set(table["status"]) == {"completed"}
    assert table["laps_completed"].dtype == np.float64 and set(table["laps_completed"]) == {3.0}


def test_a_stepped_simulation_takes_a_python_avoider(world, tmp_path):
    seen = []

    def avoider(pose, scan, goal, t_s):
        seen.append(t_s)
        return 0.2, 0.0

    sim = protean.Simulation(world("paper_empty.yaml"), out=tmp_path / "run", avoider=avoider,
                             set={"duration_s": 3, "fto.enabled": False, "output.render": False})
    while sim.step(1.0):
        pass
    assert sim.summary()["status"] == "duration_reached"
    assert len(seen) == 60 and sim.pose.y_m > 1.2  # facing +y at the start, it drove on
