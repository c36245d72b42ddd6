# protean_fto_filter with a real rosmaster (started and stopped here, on a free port): fed
# /scan and /odom from a recorded protean run, it publishes the FTO ranges protean's own
# /scan_fto holds for those ticks (within 1e-6 m, where the float32 message rounds), and
# it refuses malformed scans with a log line and goes on. It is started by its launch file,
# remapped as between a laser driver (/laser/scan_raw) and a planner (/planner/scan).
# ctest sets PROTEAN_EXE and ROS_PACKAGE_PATH (build/ros, where roslaunch finds protean).
import math
import os
import signal
import socket
import subprocess
import time

import pytest
import rosbag

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PROTEAN = os.environ.get("PROTEAN_EXE", os.path.join(REPO, "build", "bin", "protean"))
RAW, FILTERED = "/laser/scan_raw", "/planner/scan"
FED_S = 90.0  # the first 90 s of the run: five FTOs


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    root = tmp_path_factory.mktemp("node")
    run = root / "run"
    done = subprocess.run([PROTEAN, "run", os.path.join(REPO, "worlds", "paper_empty.yaml"), "--out", str(run),
                           "--set", "output.render=false", "metrics.compare_with_fto_free=false"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    bag = root / "run.bag"
    done = subprocess.run([PROTEAN, "export", str(run), "--bag", str(bag)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    topics = {"/scan": [], "/scan_fto": [], "/odom": [], "/tf": []}
    with rosbag.Bag(str(bag)) as b:
        for topic, msg, _ in b.read_messages(topics=list(topics)):
            topics[topic].append(msg)
    return run, topics


@pytest.fixture(scope="module")
def ros_graph(tmp_path_factory):
    """A rosmaster on a free port, the node under test, and this process as a rospy node."""
    home = tmp_path_factory.mktemp("ros_home")
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_HOME=str(home), ROS_LOG_DIR=str(home),
               ROS_IP="127.0.0.1")
    master = subprocess.Popen(["rosmaster", "--core", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)
    log = open(home / "node.log", "w+")
    node = None
    try:
        os.environ.update(ROS_MASTER_URI=env["ROS_MASTER_URI"], ROS_HOME=str(home), ROS_LOG_DIR=str(home),
                          ROS_IP="127.0.0.1")
        import rosgraph
        deadline = time.time() + 20
        while not rosgraph.is_master_online(env["ROS_MASTER_URI"]):
            assert time.time() < deadline, "rosmaster did not start"
            time.sleep(0.1)
        env.setdefault("ROS_PACKAGE_PATH", os.path.join(REPO, "build", "ros"))
        node = subprocess.Popen(["roslaunch", "protean", "fto_filter.launch",
                                 "scenario:=" + os.path.join(REPO, "worlds", "paper_empty.yaml"),
                                 "scan:=" + RAW, "scan_fto:=" + FILTERED,
                                 # No scan newer than the newest pose: one that overtook its
                                 # odometry is refused, and sent again (send_scan), never
                                 # taken at an older pose.
                                 "max_pose_gap_s:=0.0"], env=env, stdout=log,
                                stderr=subprocess.STDOUT)
        import rospy
        rospy.init_node("protean_test_feeder", anonymous=True, disable_signals=True)
        yield rospy, node, log
    finally:
        if node is not None:
            node.send_signal(signal.SIGINT)  # roslaunch stops its nodes on SIGINT
            node.wait(timeout=20)
        master.terminate()
        master.wait(timeout=10)
        log.close()


class Feeder:
    def __init__(self, rospy):
        from nav_msgs.msg import Odometry
        from sensor_msgs.msg import LaserScan
        self.rospy = rospy
        self.replies = {}
        self.scan = rospy.Publisher(RAW, LaserScan, queue_size=100)
        self.odom = rospy.Publisher("/odom", Odometry, queue_size=100)
        self.sub = rospy.Subscriber(FILTERED, LaserScan, self.on_reply, queue_size=100)
        deadline = time.time() + 20
        while self.scan.get_num_connections() == 0 or self.odom.get_num_connections() == 0 or \
                self.sub.get_num_connections() == 0:
            assert time.time() < deadline, "the node did not connect"
            time.sleep(0.05)

    def on_reply(self, msg):
        self.replies[msg.header.stamp.to_nsec()] = msg

    def wait_for(self, stamp_ns, timeout_s=5.0):
        deadline = time.time() + timeout_s
        while stamp_ns not in self.replies:
            if time.time() > deadline:
                return None
            time.sleep(0.0005)
        return self.replies[stamp_ns]


LEAD_NS = 500_000_000  # the odometry runs 0.5 s (10 ticks) ahead of the scans


def send_scan(publish, scan, replies, timeout_s=20.0):
    """Publishes `scan` and waits for the node's reply. Each topic keeps its own order, not
    the order between topics: under load a scan can overtake the odometry sent before it.
    The node runs with max_pose_gap_s 0, so it refuses such a scan (no pose yet) without
    taking it in, and it is sent again."""
    stamp = scan.header.stamp.to_nsec()
    deadline = time.time() + timeout_s
    while True:
        publish(scan)
        resend = time.time() + 0.5
        while stamp not in replies and time.time() < min(resend, deadline):
            time.sleep(0.0005)
        if stamp in replies or time.time() >= deadline:
            return replies.get(stamp)


def start_odom(tf_msg):
    """The start pose (the bag's /tf at t = 0) as an Odometry: a robot's odometry runs before its laser."""
    from nav_msgs.msg import Odometry
    odom = Odometry()
    base = next(t for t in tf_msg.transforms if t.header.frame_id == "odom")
    odom.header.stamp = base.header.stamp
    odom.header.frame_id = "odom"
    odom.pose.pose.position.x = base.transform.translation.x
    odom.pose.pose.position.y = base.transform.translation.y
    odom.pose.pose.orientation = base.transform.rotation
    return odom


def test_the_node_injects_the_ftos_protean_injected(recorded, ros_graph):
    _, topics = recorded
    rospy, node, log = ros_graph
    feeder = Feeder(rospy)
    expected = {m.header.stamp.to_nsec(): m for m in topics["/scan_fto"]}
    # The odometry runs ahead of the scans: the pose at a scan's stamp is there when the
    # scan comes (send_scan sends it again if it was not).
    odoms = [start_odom(topics["/tf"][0])] + topics["/odom"]
    sent = 0
    compared = fto_rays = 0
    for scan in topics["/scan"]:
        stamp = scan.header.stamp.to_nsec()
        if stamp > FED_S * 1e9 or stamp not in expected:
            continue
        while sent < len(odoms) and odoms[sent].header.stamp.to_nsec() <= stamp + LEAD_NS:
            feeder.odom.publish(odoms[sent])
            sent += 1
        got = send_scan(feeder.scan.publish, scan, feeder.replies)
        assert got is not None, f"no filtered scan for t = {stamp / 1e9} s; node log:\n" + open(log.name).read()
        want = expected[stamp]
        assert len(got.ranges) == len(want.ranges)
        for g, w, real in zip(got.ranges, want.ranges, scan.ranges):
            assert (math.isinf(g) and math.isinf(w)) or abs(g - w) <= 1e-6, (stamp / 1e9, g, w)
            fto_rays += math.isfinite(w) and not math.isfinite(real)
        compared += 1
    assert compared >= FED_S * 20 - 1
    assert fto_rays > 50, "the fed stretch holds FTOs"
    assert node.poll() is None


def test_malformed_scans_are_refused_with_a_log_line(recorded, ros_graph):
    from sensor_msgs.msg import LaserScan
    _, topics = recorded
    rospy, node, log = ros_graph
    feeder = Feeder(rospy)
    last = max(feeder.replies) if feeder.replies else 0
    base = topics["/scan"][int(FED_S * 20) + 5]

    def variant(dt_ns, **fields):
        m = LaserScan()
        m.header = type(base.header)()
        m.header.frame_id = base.header.frame_id
        m.header.stamp = rospy.Time.from_sec((base.header.stamp.to_nsec() + dt_ns) / 1e9)
        for name in ("angle_min", "angle_max", "angle_increment", "scan_time", "range_min", "range_max"):
            setattr(m, name, getattr(base, name))
        m.ranges = list(base.ranges)
        for k, v in fields.items():
            setattr(m, k, v)
        return m

    # The odometry up to the base scan's stamp, if the first test did not feed it so far.
    for odom in topics["/odom"]:
        if FED_S * 1e9 + LEAD_NS < odom.header.stamp.to_nsec() <= base.header.stamp.to_nsec():
            feeder.odom.publish(odom)
    time.sleep(0.5)
    bad = [
        (variant(0, ranges=[]), "no rays"),
        (variant(1000, intensities=[1.0, 2.0]), "intensities for"),
        (variant(2000, angle_max=base.angle_max + 1.0), "is not angle_min + (n - 1) angle_increment"),
        (variant(3000, range_min=1.0, range_max=0.5), "range limits"),
        (variant(10 ** 9 * 30), "the newest pose is"),
    ]
    for msg, _ in bad:
        feeder.scan.publish(msg)
        time.sleep(1.1)  # one log line a second for each kind
    # A scan with NaN and -inf readings is read (NaN as no return, -inf as range_min) and
    # passed through where no FTO is: the output holds them bit for bit.
    odd = variant(4000, ranges=[float("nan"), float("-inf")] + list(base.ranges[2:]))
    feeder.scan.publish(odd)
    got = feeder.wait_for(odd.header.stamp.to_nsec())
    assert got is not None, open(log.name).read()
    assert math.isnan(got.ranges[0]) and got.ranges[1] == float("-inf")
    # Out of order: a scan older than the last one accepted.
    feeder.scan.publish(variant(3500))
    time.sleep(1.0)
    text = open(log.name).read()
    for _, words in bad:
        assert words in text, (words, text)
    assert "out of order" in text
    assert node.poll() is None, "the node must not crash"
    assert not any(s in feeder.replies for s in (m.header.stamp.to_nsec() for m, _ in bad))
    assert last < max(feeder.replies)


def node_binary():
    package = os.path.join(os.environ.get("ROS_PACKAGE_PATH", os.path.join(REPO, "build", "ros")).split(":")[0],
                           "protean")
    return os.path.join(package, "protean_fto_filter")


def test_fto_parameters_override_the_scenario(recorded, ros_graph, tmp_path):
    """~fto/KEY sets the scenario's fto.KEY: with t_s = 1 s the first FTO comes at 1 s, not 11.5 s."""
    from nav_msgs.msg import Odometry
    from sensor_msgs.msg import LaserScan
    _, topics = recorded
    rospy, _, _ = ros_graph
    log = open(tmp_path / "second.log", "w+")
    second = subprocess.Popen([node_binary(), "__name:=second_filter", "scan:=/second/scan",
                               "scan_fto:=/second/scan_fto", "odom:=/second/odom",
                               "_scenario:=" + os.path.join(REPO, "worlds", "paper_empty.yaml"),
                               "_fto/t_s_range_s:=[1.0, 1.0]", "_fto/t_a_range_s:=[0.5, 0.5]",
                               "_max_pose_gap_s:=0.0"],
                              stdout=log, stderr=subprocess.STDOUT)
    try:
        replies = {}
        scan_pub = rospy.Publisher("/second/scan", LaserScan, queue_size=100)
        odom_pub = rospy.Publisher("/second/odom", Odometry, queue_size=100)
        sub = rospy.Subscriber("/second/scan_fto", LaserScan,
                               lambda m: replies.__setitem__(m.header.stamp.to_nsec(), m), queue_size=100)
        deadline = time.time() + 20
        while scan_pub.get_num_connections() == 0 or odom_pub.get_num_connections() == 0 or \
                sub.get_num_connections() == 0:
            assert time.time() < deadline, "the second node did not connect:\n" + open(log.name).read()
            time.sleep(0.05)
        odoms = [start_odom(topics["/tf"][0])] + topics["/odom"]
        sent = 0
        for scan in topics["/scan"][:60]:  # the first 3 s
            stamp = scan.header.stamp.to_nsec()
            while sent < len(odoms) and odoms[sent].header.stamp.to_nsec() <= stamp + LEAD_NS:
                odom_pub.publish(odoms[sent])
                sent += 1
            assert send_scan(scan_pub.publish, scan, replies) is not None, "no reply:\n" + open(log.name).read()
        with_fto = sorted(s / 1e9 for s, m in replies.items() if any(math.isfinite(r) for r in m.ranges))
        assert with_fto, open(log.name).read()
        # Active 0.5 s after a 1 s wait, twice in 3 s: from 1 s to 1.5 s and from 2.5 s on.
        first = [t for t in with_fto if t < 2.0]
        assert first[0] == pytest.approx(1.0, abs=1e-6) and first[-1] <= 1.5 + 1e-6
        assert min(t for t in with_fto if t >= 2.0) == pytest.approx(2.5, abs=0.06)
    finally:
        second.send_signal(signal.SIGINT)
        second.wait(timeout=10)
        log.close()


def test_a_bad_fto_parameter_stops_the_node_with_its_name(ros_graph, tmp_path):
    done = subprocess.run([node_binary(), "__name:=bad_filter", "_fto/t_s_range_s:=[5.0, 1.0]"],
                          capture_output=True, text=True, timeout=30)
    assert done.returncode == 2
    assert "fto.t_s_range_s" in done.stdout + done.stderr
