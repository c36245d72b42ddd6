"""Counts the messages on the topics named on the command line until SIGINT, then writes
{topic: count} as JSON to the file named first (tests/ros/test_protean_ros.py)."""
import json
import signal
import sys
import threading

import rospy

out, topics = sys.argv[1], sys.argv[2:]
counts = {t: 0 for t in topics}
lock = threading.Lock()
done = threading.Event()


def counter(topic):
    def count(_):
        with lock:
            counts[topic] += 1
    return count


rospy.init_node("protean_topic_counter", anonymous=True, disable_signals=True)
subscribers = [rospy.Subscriber(t, rospy.AnyMsg, counter(t), queue_size=1000) for t in topics]
signal.signal(signal.SIGINT, lambda *_: done.set())
print("counting", flush=True)
done.wait()
with lock, open(out, "w") as f:
    json.dump(counts, f)
