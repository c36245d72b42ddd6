"""Counts the messages on the topics named on the command line until SIGINT, then writes
{topic: count} as JSON to the file named first (tests/ros/test_protean_ros.py).

    topic_counter.py OUT [--connected TOPIC]... TOPIC...

It prints "counting" once every --connected topic has a publisher connected: a topic whose
publisher is already up (the example controller's /cmd_vel) would otherwise lose its first
messages to the connection still being made when they are sent. It exits 2 if one does not
connect within 30 s. After SIGINT it goes on counting until the topics fall quiet."""
import json
import signal
import sys
import threading
import time

import rospy

out, args = sys.argv[1], sys.argv[2:]
connected, topics = [], []
while args:
    if args[0] == "--connected":
        connected.append(args[1])
        args = args[2:]
    else:
        topics.append(args.pop(0))
counts = {t: 0 for t in topics}
lock = threading.Lock()
done = threading.Event()


def counter(topic):
    def count(_):
        with lock:
            counts[topic] += 1
    return count


rospy.init_node("protean_topic_counter", anonymous=True, disable_signals=True)
subscribers = {t: rospy.Subscriber(t, rospy.AnyMsg, counter(t), queue_size=1000) for t in topics}
deadline = time.time() + 30
for topic in connected:
    while subscribers[topic].get_num_connections() == 0:
        if time.time() > deadline:
            print(f"no publisher of {topic} connected in 30 s", flush=True)
            sys.exit(2)
        time.sleep(0.05)
signal.signal(signal.SIGINT, lambda *_: done.set())
print("counting", flush=True)
done.wait()
# What is still on its way is counted: it writes once no message has come for 0.5 s (at most 5 s).
total = -1
for _ in range(10):
    with lock:
        now = sum(counts.values())
    if now == total:
        break
    total = now
    time.sleep(0.5)
with lock, open(out, "w") as f:
    json.dump(counts, f)
