#!/usr/bin/env python3
"""A small ROS 1 controller for `protean ros` (docs/ros.md): it drives protean's robot round
its patrol from what the run publishes each control tick (/odom, /scan_fto, /protean/goal),
one /cmd_vel for each /scan_fto. It heads for the goal, and when a hit (real or fictive:
it cannot tell, which is the method's point) lies in its way it creeps and turns toward
the freer side until the way is clear. Run it beside `protean ros`:

    /usr/bin/python3 tools/ros/examples/lap_controller.py

It assumes the default scenario rates (sensor and control both 20 Hz): it acts on the
tick whose /odom, /scan_fto and /protean/goal have all come, so the run is the same each
time it is made in lock-step.
"""
import math
import threading

import rospy
from geometry_msgs.msg import PointStamped, Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan

CRUISE_MPS = 0.25
MAX_TURN_RADPS = math.radians(90)
HEADING_GAIN = 2.0
CORRIDOR_HALF_M = 0.2  # a hit this close to the line ahead is in the way
LOOK_AHEAD_M = 0.45
CREEP_MPS = 0.05


def wrap(a):
    return math.atan2(math.sin(a), math.cos(a))


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


class LapController:
    def __init__(self):
        self.lock = threading.Lock()
        self.ticks = {}  # stamp -> {"odom": ..., "scan": ..., "goal": ...}
        self.pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        rospy.Subscriber("odom", Odometry, lambda m: self.arrived("odom", m), queue_size=100)
        rospy.Subscriber("scan_fto", LaserScan, lambda m: self.arrived("scan", m), queue_size=100)
        rospy.Subscriber("protean/goal", PointStamped, lambda m: self.arrived("goal", m), queue_size=100)

    def arrived(self, kind, msg):
        with self.lock:
            stamp = msg.header.stamp.to_nsec()
            tick = self.ticks.setdefault(stamp, {})
            tick[kind] = msg
            if len(tick) < 3:
                return
            for old in [s for s in self.ticks if s <= stamp]:
                del self.ticks[old]
            self.pub.publish(self.command(tick["odom"], tick["scan"], tick["goal"]))

    @staticmethod
    def command(odom, scan, goal):
        p = odom.pose.pose
        x, y, yaw = p.position.x, p.position.y, yaw_of(p.orientation)
        error = wrap(math.atan2(goal.point.y - y, goal.point.x - x) - yaw)
        in_way, left, right = False, 0, 0
        for i, r in enumerate(scan.ranges):
            if not math.isfinite(r):
                continue
            a = scan.angle_min + i * scan.angle_increment
            ahead, side = r * math.cos(a), r * math.sin(a)
            if 0.0 < ahead < LOOK_AHEAD_M and abs(side) < CORRIDOR_HALF_M:
                in_way = True
            if 0.0 < ahead < LOOK_AHEAD_M:
                left += side > 0
                right += side <= 0
        cmd = Twist()
        if in_way:
            cmd.linear.x = CREEP_MPS
            cmd.angular.z = 0.8 * MAX_TURN_RADPS * (1.0 if left < right else -1.0)
        else:
            cmd.linear.x = CRUISE_MPS * max(0.0, math.cos(error))
            cmd.angular.z = max(-MAX_TURN_RADPS, min(MAX_TURN_RADPS, HEADING_GAIN * error))
        return cmd


if __name__ == "__main__":
    rospy.init_node("protean_lap_controller")
    LapController()
    rospy.spin()
