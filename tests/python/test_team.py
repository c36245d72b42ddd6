"""protean.run_team and protean.load of a team's folder: each robot's arrays, and bad input."""
import csv
import os

import numpy as np
import pytest

import protean

TEAM = {"team.size": 2, "physics.engine": "kinematic", "mission.laps": 1, "fto.enabled": False}


def test_a_teams_robots_are_runs_whose_arrays_equal_their_csv_files(world, tmp_path):
    out = tmp_path / "team"
    team = protean.run_team(world("paper_empty.yaml"), out=out, set=TEAM)
    assert team.status == "completed"
    assert team.summary["size"] == 2 and team.summary["collisions"] == 0
    assert len(team.robots) == 2
    for k, robot in enumerate(team.robots):
        assert robot.out == os.path.join(str(out), f"robot{k}")
        assert robot.summary["laps_completed"] == 1
        x = robot.trajectory["x_m"]
        assert x.dtype == np.float64 and len(x) > 100
        # The same column read by Python's csv module, apart from the module's reader.
        with open(os.path.join(robot.out, "trajectory.csv"), newline="") as f:
            rows = list(csv.DictReader(f))
        np.testing.assert_array_equal(x, np.array([float(row["x_m"]) for row in rows]))
        assert len(robot.laps["duration_s"]) == 1
    # Robot 1 starts half the 40 m loop on from robot 0, at (11, 11); its first row is a tick later.
    assert team.robots[1].trajectory["x_m"][0] == pytest.approx(11.0, abs=0.01)
    assert team.robots[1].trajectory["y_m"][0] == pytest.approx(11.0, abs=0.01)
    assert team.metrics["laps"] == 2
    loaded = protean.load(out)
    assert isinstance(loaded, protean.Team) and loaded.summary == team.summary
    # A robot's own folder loads as a run.
    assert isinstance(protean.load(out / "robot0"), protean.Run)
    # Into the same folder again: refused unless overwrite.
    with pytest.raises(protean.ScenarioError, match="already holds"):
        protean.run_team(world("paper_empty.yaml"), out=out, set=TEAM)
    assert protean.run_team(world("paper_empty.yaml"), out=out, set=TEAM, overwrite=True).status == "completed"


def test_a_bad_team_is_refused_with_its_key_and_nothing_written(world, tmp_path):
    out = tmp_path / "bad"
    with pytest.raises(protean.ScenarioError, match="team.size"):
        protean.run_team(world("paper_empty.yaml"), out=out, set={**TEAM, "team.size": 40})
    assert not out.exists()
