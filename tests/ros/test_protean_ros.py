# protean ros: protean's Bullet robot driven over ROS 1 by the example controller
# (tools/ros/examples/lap_controller.py), with a real rosmaster on a free port. The lap
# completes with no collision and the run folder holds the mission's and the adversaries'
# figures; without a controller, or without a master, it says so and exits 2.
import json
import os
import signal
import socket
import subprocess
import time

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PROTEAN = os.environ.get("PROTEAN_EXE", os.path.join(REPO, "build", "bin", "protean"))
CONTROLLER = os.path.join(REPO, "tools", "ros", "examples", "lap_controller.py")


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def master(tmp_path):
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_HOME=str(tmp_path),
               ROS_LOG_DIR=str(tmp_path), ROS_IP="127.0.0.1")
    proc = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        import rosgraph
        deadline = time.time() + 20
        while not rosgraph.is_master_online(env["ROS_MASTER_URI"]):
            assert time.time() < deadline, "rosmaster did not start"
            time.sleep(0.1)
        yield env
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def test_the_example_controller_drives_a_lap_of_paper_empty(master, tmp_path):
    log = open(tmp_path / "controller.log", "w+")
    controller = subprocess.Popen(["/usr/bin/python3", CONTROLLER], env=master, stdout=log, stderr=subprocess.STDOUT)
    topics = ["/clock", "/scan", "/scan_fto", "/odom", "/tf", "/tf_static", "/protean/goal", "/cmd_vel"]
    counter = subprocess.Popen(["/usr/bin/python3", os.path.join(os.path.dirname(__file__), "topic_counter.py"),
                                str(tmp_path / "counts.json"), "--connected", "/cmd_vel", *topics], env=master,
                               stdout=subprocess.PIPE, text=True)
    # It waits for the controller's /cmd_vel to connect; protean's topics connect as protean
    # advertises them, while protean waits for the controller.
    assert counter.stdout.readline().strip() == "counting"
    try:
        out = tmp_path / "run"
        done = subprocess.run([PROTEAN, "ros", os.path.join(REPO, "worlds", "paper_empty.yaml"), "--out", str(out),
                               "--quiet", "--no-render"], env=master, capture_output=True, text=True, timeout=400)
        assert done.returncode == 0, done.stdout + done.stderr + open(log.name).read()
    finally:
        time.sleep(0.5)
        for proc in (controller, counter):
            proc.send_signal(signal.SIGINT)
            proc.wait(timeout=10)
        log.close()
    summary = json.loads((out / "summary.json").read_text())
    # Every topic protean ros publishes, at its rate: each of the run's 20 Hz ticks.
    ticks = round(summary["sim_time_s"] * 20)
    counts = json.loads((tmp_path / "counts.json").read_text())
    for topic in ("/clock", "/scan", "/scan_fto", "/odom", "/tf", "/protean/goal", "/cmd_vel"):
        assert counts[topic] >= ticks - 2, (topic, counts[topic], ticks)
    assert counts["/tf_static"] == 1
    assert summary["status"] == "completed"
    assert summary["laps_completed"] == 1
    assert summary["collisions"] == 0
    metrics = summary["metrics"]
    scenario = (out / "scenario.yaml").read_text()
    assert 'avoider: "ros_cmd_vel"' in scenario and "engine: bullet" in scenario
    # The mission's and the adversaries' figures, as any run's.
    for key in ("mtbfto_measured_s", "firing_fraction_cv", "firing_fraction_imm", "ambush_hit_weakest_in_sample",
                "aware_recall", "max_reach_error_m"):
        assert key in metrics, key
    assert summary["ftos"] > 0 and metrics["ftos"] > 0
    # The trajectory is the robot's, driven by the node: round the 10 m square.
    rows = (out / "trajectory.csv").read_text().splitlines()
    assert len(rows) > 2000


def test_without_a_controller_it_waits_then_says_so(master, tmp_path):
    done = subprocess.run([PROTEAN, "ros", "paper_empty", "--out", str(tmp_path / "run"), "--wait", "1"], env=master,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert "no node subscribed to /scan_fto and published /cmd_vel" in done.stderr
    assert not (tmp_path / "run").exists()


def test_without_a_master_it_says_so(tmp_path):
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{free_port()}", ROS_HOME=str(tmp_path))
    done = subprocess.run([PROTEAN, "ros", "paper_empty", "--out", str(tmp_path / "run")], env=env,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "no ROS master" in done.stderr


def test_a_team_and_another_avoider_are_refused(master, tmp_path):
    done = subprocess.run([PROTEAN, "ros", "paper_empty", "--set", "team.size=2"], env=master, capture_output=True,
                          text=True, timeout=60)
    assert done.returncode == 2 and "team" in done.stderr
    done = subprocess.run([PROTEAN, "ros", "paper_empty", "--set", "controller.avoider=bug0"], env=master,
                          capture_output=True, text=True, timeout=60)
    assert done.returncode == 2 and "/cmd_vel" in done.stderr


def test_real_time_keeps_the_simulated_clock_to_the_wall_clock(master, tmp_path):
    controller = subprocess.Popen(["/usr/bin/python3", CONTROLLER], env=master, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL)
    try:
        started = None
        proc = subprocess.Popen([PROTEAN, "ros", "paper_empty", "--out", str(tmp_path / "run"), "--realtime",
                                 "--duration", "3", "--no-render"], env=master, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)
        for line in proc.stdout:
            if line.startswith("protean ros: waiting"):
                started = time.time()
                break
        out, err = proc.communicate(timeout=60)
        wall_s = time.time() - started
        assert proc.returncode == 0, out + err
    finally:
        controller.send_signal(signal.SIGINT)
        controller.wait(timeout=10)
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["status"] == "duration_reached"
    assert summary["sim_time_s"] == pytest.approx(3.0, abs=0.06)
    # 3 s simulated take 3 s of wall time (and a little to connect and to write the folder).
    assert 2.9 <= wall_s <= 8.0, wall_s
