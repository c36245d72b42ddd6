# protean export RUN --bag FILE, read back with Debian's python3-rosbag: every topic at
# its rate, /odom equal to trajectory.csv, /scan_fto holding the FTOs the avoider saw, and
# bad input refused with nothing written. ctest sets PROTEAN_EXE (run by hand:
# PROTEAN_EXE=build/bin/protean /usr/bin/python3 -m pytest tests/ros).
import csv
import math
import os
import shutil
import statistics
import subprocess

import pytest
import rosbag

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PROTEAN = os.environ.get("PROTEAN_EXE", os.path.join(REPO, "build", "bin", "protean"))


def protean(*args):
    return subprocess.run([PROTEAN, *args], capture_output=True, text=True)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """A 1-lap paper_empty run on Bullet (its default) and its bag."""
    root = tmp_path_factory.mktemp("export")
    run = root / "run"
    done = protean("run", os.path.join(REPO, "worlds", "paper_empty.yaml"), "--out", str(run),
                   "--set", "output.render=false", "metrics.compare_with_fto_free=false")
    assert done.returncode == 0, done.stderr
    bag = root / "run.bag"
    done = protean("export", str(run), "--bag", str(bag))
    assert done.returncode == 0, done.stderr
    assert "trajectory.csv (" in done.stdout and "byte for byte" in done.stdout
    with rosbag.Bag(str(bag)) as b:
        messages = {}
        for topic, msg, t in b.read_messages():
            messages.setdefault(topic, []).append((msg, t))
    return run, bag, messages


def stamps(messages, topic):
    return [m.header.stamp.to_sec() for m, _ in messages[topic]]


def test_rosbag_info_and_check_accept_the_bag(exported):
    _, bag, _ = exported
    for verb in ("info", "check"):
        done = subprocess.run(["rosbag", verb, str(bag)], capture_output=True, text=True)
        assert done.returncode == 0, done.stdout + done.stderr
    assert "does not need any migrations" in subprocess.run(
        ["rosbag", "check", str(bag)], capture_output=True, text=True).stdout


def test_every_topic_is_there_at_its_rate(exported):
    run, _, messages = exported
    assert set(messages) == {"/scan", "/scan_fto", "/odom", "/tf", "/tf_static", "/joint_states", "/cmd_vel",
                             "/protean/ftos", "/protean/world", "/robot_description"}
    rows = read_csv(run / "trajectory.csv")
    # paper_empty: sensor, control and trajectory rows all at 20 Hz.
    for topic in ("/scan", "/scan_fto", "/odom", "/joint_states"):
        t = stamps(messages, topic)
        assert t == sorted(t)
        assert statistics.median(b - a for a, b in zip(t, t[1:])) == pytest.approx(0.05, abs=1e-9)
    assert len(messages["/odom"]) == len(rows)
    assert len(messages["/joint_states"]) == len(rows)
    # /cmd_vel: one per control tick, as /scan_fto; /tf: each row and the start.
    assert len(messages["/cmd_vel"]) == len(messages["/scan_fto"])
    assert len(messages["/tf"]) == len(rows) + 1
    for topic in ("/tf_static", "/protean/world", "/robot_description"):
        assert len(messages[topic]) == 1
    # The latched topics say so, for rosbag play.
    with rosbag.Bag(str(exported[1])) as b:
        latched = {c.topic: c.header.get("latching") for c in b._connections.values()}
    assert latched["/tf_static"] in ("1", b"1") and latched["/robot_description"] in ("1", b"1")
    # The URDF is the robot's, and the frames name its links.
    urdf = messages["/robot_description"][0][0].data
    assert "<robot name=\"patrol_bot\">" in urdf
    children = {tf.child_frame_id for tf in messages["/tf"][1][0].transforms}
    assert children == {"odom", "base_link", "left_wheel", "right_wheel"}
    statics = {tf.child_frame_id for tf in messages["/tf_static"][0][0].transforms}
    assert "laser" in statics and "caster" in statics


def test_odom_equals_trajectory_csv(exported):
    run, _, messages = exported
    rows = read_csv(run / "trajectory.csv")
    for (msg, _), row in zip(messages["/odom"], rows):
        assert msg.header.stamp.to_sec() == pytest.approx(float(row["t_s"]), abs=1e-9)
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        assert (p.x, p.y) == (float(row["x_m"]), float(row["y_m"]))
        yaw = 2.0 * math.atan2(q.z, q.w)
        assert math.remainder(yaw - float(row["yaw_rad"]), 2 * math.pi) == pytest.approx(0.0, abs=1e-12)
        assert msg.twist.twist.linear.x == float(row["v_forward_mps"])
        assert msg.twist.twist.angular.z == float(row["omega_radps"])
    # The wheels turn forward as the robot drives on (joint speeds from the row).
    js, _ = messages["/joint_states"][len(rows) // 2]
    assert js.velocity[0] > 0 and js.velocity[1] > 0


def distance_to_segment(p, a, b):
    ab = (b[0] - a[0], b[1] - a[1])
    t = ((p[0] - a[0]) * ab[0] + (p[1] - a[1]) * ab[1]) / (ab[0] ** 2 + ab[1] ** 2)
    t = min(1.0, max(0.0, t))
    return math.hypot(p[0] - a[0] - t * ab[0], p[1] - a[1] - t * ab[1])


def test_scan_fto_holds_each_fto_at_its_distance(exported):
    run, _, messages = exported
    ftos = read_csv(run / "ftos.csv")
    assert ftos, "the run has FTOs"
    rows = {round(float(r["t_s"]), 6): r for r in read_csv(run / "trajectory.csv")}
    scans = {round(m.header.stamp.to_sec(), 6): m for m, _ in messages["/scan"]}
    sensed = {round(m.header.stamp.to_sec(), 6): m for m, _ in messages["/scan_fto"]}
    thickness_m = 0.01  # paper_empty's fto.thickness_m
    checked = 0
    for fto in ftos:
        t = round(float(fto["placed_s"]), 6)
        real, seen = scans[t], sensed[t]
        # An empty world: the real scan has no return, so the nearest range is the FTO's.
        if any(math.isfinite(r) for r in real.ranges):
            continue
        row = rows[t]  # the pose the scan was taken from (the mount is over the chassis origin)
        origin = (float(row["x_m"]), float(row["y_m"]))
        d = distance_to_segment(origin, (float(fto["x1_m"]), float(fto["y1_m"])),
                                (float(fto["x2_m"]), float(fto["y2_m"]))) - thickness_m / 2
        nearest = min(seen.ranges)
        # The nearest ray is at most half a ray spacing off the perpendicular to the FTO.
        assert d - 1e-6 <= nearest <= d / math.cos(seen.angle_increment / 2) + 1e-6, (fto["index"], d, nearest)
        # Rays that miss read +inf (REP 117); the FTO is seen only where it is.
        assert sum(math.isfinite(r) for r in seen.ranges) < len(seen.ranges) / 2
        checked += 1
    assert checked >= len(ftos) // 2


def test_fto_markers_follow_the_active_ftos(exported):
    run, _, messages = exported
    ftos = read_csv(run / "ftos.csv")
    shown = [(m, t) for m, t in messages["/protean/ftos"] if len(m.markers) > 1]
    # Each FTO appears once, at its placement tick, with its index as the marker id.
    assert [m.markers[1].id for m, _ in shown] == [int(f["index"]) for f in ftos]
    for (m, _), fto in zip(shown, ftos):
        assert m.markers[0].action == 3  # DELETEALL, then the active one
        assert m.markers[1].header.stamp.to_sec() == pytest.approx(float(fto["placed_s"]), abs=1e-9)
    world = messages["/protean/world"][0][0]
    assert {mk.ns for mk in world.markers} == {"workspace", "contour", "cross_section"}


def test_bad_input_is_refused_with_nothing_written(exported, tmp_path):
    run, bag, _ = exported
    # A bag path in a folder that does not exist.
    missing = tmp_path / "no_such_folder" / "run.bag"
    done = protean("export", str(run), "--bag", str(missing))
    assert done.returncode == 2 and "does not exist" in done.stderr
    assert not missing.parent.exists()
    # A folder without scenario.yaml.
    empty = tmp_path / "not_a_run"
    empty.mkdir()
    out = tmp_path / "x.bag"
    done = protean("export", str(empty), "--bag", str(out))
    assert done.returncode == 2 and "no scenario.yaml" in done.stderr
    assert not out.exists()
    # An existing bag is kept without --overwrite.
    before = bag.read_bytes()
    done = protean("export", str(run), "--bag", str(bag))
    assert done.returncode == 2 and "--overwrite" in done.stderr
    assert bag.read_bytes() == before
    # A run folder whose trajectory.csv no longer matches the run: refused, no bag.
    edited = tmp_path / "edited"
    shutil.copytree(run, edited)
    lines = (edited / "trajectory.csv").read_text().splitlines(keepends=True)
    lines[10] = lines[10].replace(",", ",9", 1)
    (edited / "trajectory.csv").write_text("".join(lines))
    done = protean("export", str(edited), "--bag", str(out))
    assert done.returncode == 3 and "differs from" in done.stderr and "row 10" in done.stderr
    assert not out.exists() and not (tmp_path / "x.bag.partial").exists()


def run_team(tmp_path):
    """A team of 2 on the kinematic engine, 1 lap: its folder."""
    team = tmp_path / "team"
    done = protean("run", os.path.join(REPO, "worlds", "paper_empty.yaml"), "--out", str(team), "--set",
                   "team.size=2", "physics.engine=kinematic", "output.render=false",
                   "metrics.compare_with_fto_free=false")
    assert done.returncode == 0, done.stderr
    return team


def test_a_team_exports_each_robot_under_its_namespace(tmp_path):
    team = run_team(tmp_path)
    bag = tmp_path / "team.bag"
    done = protean("export", str(team), "--bag", str(bag))
    assert done.returncode == 0, done.stderr
    for k in (0, 1):
        assert f"robot{k}/trajectory.csv (" in done.stdout
    with rosbag.Bag(str(bag)) as b:
        topics = set(b.get_type_and_topic_info().topics)
        odom = {k: [m for _, m, _ in b.read_messages(topics=[f"/robot{k}/odom"])] for k in (0, 1)}
        tf = [m for _, m, _ in b.read_messages(topics=["/tf"])]
        statics = [m for _, m, _ in b.read_messages(topics=["/tf_static"])]
    for k in (0, 1):
        for name in ("scan", "scan_fto", "odom", "joint_states", "cmd_vel", "protean/ftos", "robot_description"):
            assert f"/robot{k}/{name}" in topics, (k, name)
    assert {"/tf", "/tf_static", "/protean/world"} <= topics
    assert "/scan" not in topics and "/odom" not in topics
    # Each robot's /odom is its own trajectory.csv.
    for k in (0, 1):
        rows = read_csv(team / f"robot{k}" / "trajectory.csv")
        assert len(odom[k]) == len(rows)
        for msg, row in zip(odom[k], rows):
            assert (msg.pose.pose.position.x, msg.pose.pose.position.y) == (float(row["x_m"]), float(row["y_m"]))
        assert odom[k][0].header.frame_id == f"robot{k}/odom"
        assert odom[k][0].child_frame_id == f"robot{k}/base_link"
    frames = {(t.header.frame_id, t.child_frame_id) for m in tf[:4] for t in m.transforms}
    assert ("map", "robot0/odom") in frames and ("map", "robot1/odom") in frames
    assert {t.child_frame_id for t in statics[0].transforms} >= {"robot0/laser", "robot1/laser"}


def test_a_team_folder_without_its_scenario_is_refused(tmp_path):
    team = run_team(tmp_path)
    (team / "team_scenario.yaml").unlink()  # as a team's folder written before teams kept it
    out = tmp_path / "team.bag"
    done = protean("export", str(team), "--bag", str(out))
    assert done.returncode == 2 and "team_scenario.yaml" in done.stderr and "run the team again" in done.stderr
    assert not out.exists()
