"""A Python avoider: called at the control rate, through the command limiter, motors and physics."""
import math

import numpy as np

import protean

NO_FTOS = {"mission.laps": 1, "fto.enabled": False, "output.render": False}


def to_goal(pose, scan, goal, t_s):
    """Turn toward the goal, drive when roughly facing it (no avoidance: paper_empty is empty)."""
    heading = math.atan2(goal[1] - pose.y_m, goal[0] - pose.x_m)
    error = math.atan2(math.sin(heading - pose.yaw_rad), math.cos(heading - pose.yaw_rad))
    return (0.25 if abs(error) < 0.5 else 0.0), 2.0 * error


def test_a_python_avoider_that_drives_to_the_goal_completes_a_lap(world, tmp_path):
    calls = []

    def avoider(pose, scan, goal, t_s):
        calls.append((t_s, len(scan.range_m), scan.max_range_m))
        assert isinstance(scan.angle_rad, np.ndarray) and isinstance(scan.range_m, np.ndarray)
        assert not scan.range_m.flags.writeable
        return to_goal(pose, scan, goal, t_s)

    run = protean.run(world("paper_empty.yaml"), out=tmp_path / "run", set=NO_FTOS, avoider=avoider)
    assert run.status == "completed", run.message
    assert run.summary["laps_completed"] == 1
    # At the control rate (20 Hz), 72 rays, and the scenario names the function.
    steps = np.diff([t for t, _, _ in calls])
    np.testing.assert_allclose(steps, 0.05, atol=1e-9)
    assert calls[0][1] == 72 and calls[0][2] > 0
    assert "python_avoider_" in (tmp_path / "run" / "scenario.yaml").read_text()
    # Its commands went through the limiter: the command never beats the cruise speed.
    assert run.trajectory["cmd_v_mps"].max() <= 0.25 + 1e-12
    assert set(run.trajectory["mode"]) == {"python"}


def test_the_avoider_sees_the_scan_after_fto_injection(world, tmp_path):
    fictive = []

    def avoider(pose, scan, goal, t_s):
        fictive.append(np.count_nonzero(scan.range_m < scan.max_range_m))
        return to_goal(pose, scan, goal, t_s)

    settings = {"duration_s": 60, "output.render": False, "metrics.compare_with_fto_free": False}
    run = protean.run(world("paper_empty.yaml"), out=tmp_path / "run", set=settings, avoider=avoider)
    assert run.status == "duration_reached"
    # paper_empty has no real obstacle: every ray that hit something hit an FTO.
    assert len(run.ftos["index"]) > 0 and max(fictive) > 0


def test_an_exception_in_the_avoider_ends_the_run_with_its_traceback(world, tmp_path):
    def clumsy(pose, scan, goal, t_s):
        if t_s > 2.0:
            raise ZeroDivisionError("no idea where to go")
        return 0.2, 0.0

    run = protean.run(world("paper_empty.yaml"), out=tmp_path / "run", set=NO_FTOS, avoider=clumsy)
    assert run.status == "avoider_error"
    assert "Traceback" in run.message and "ZeroDivisionError: no idea where to go" in run.message
    assert "in clumsy" in run.message
    assert 2.0 < run.summary["sim_time_s"] < 2.2
    assert run.summary["message"] == run.message
    assert (tmp_path / "run" / "trajectory.csv").exists()


def test_a_bad_return_value_ends_the_run_saying_what_was_expected(world, tmp_path):
    run = protean.run(world("paper_empty.yaml"), out=tmp_path / "run", set=NO_FTOS,
                      avoider=lambda pose, scan, goal, t_s: 0.2)
    assert run.status == "avoider_error"
    assert "(v_mps, omega_radps)" in run.message
