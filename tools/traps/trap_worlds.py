#!/usr/bin/env python3
"""More trap worlds than the repository ships, to try an avoider on the class of problem.

  trap_worlds.py random N SEED OUT     N random worlds (walls, boxes, U's in any
                                       orientation, and for some the goal in a ring with
                                       one gap of 0.2 to 1.2 m) in a closed 12 m
                                       workspace, start on the left, goal on the right;
                                       each says in its
                                       description what a complete avoider must do,
                                       from a grid search of the free space
  trap_worlds.py variants OUT FILE...  each world rotated by 90, 180, 270 deg and
                                       mirrored (7 variants): the same trap met from
                                       every side
  trap_worlds.py check COMPARE.csv WORLD...
                                       compares `protean compare` results with what
                                       each world expects; exit 1 on any miss

The expectation (description "expect: completed|unreachable|any"): completed when a
disc of radius 0.36 m (the clearance and a margin) can reach the goal, unreachable when
not even a disc of the body's 0.2 m can, any in between (passages too narrow for the
clearance but not for the body). Needs python3-yaml.
"""
import csv
import math
import random
import sys
from collections import deque

import yaml

GRID_M = 0.05


def rectangle(cx, cy, sx, sy, yaw_deg):
    c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
    return [(cx + c * dx - s * dy, cy + s * dx + c * dy)
            for dx, dy in ((-sx / 2, -sy / 2), (sx / 2, -sy / 2), (sx / 2, sy / 2), (-sx / 2, sy / 2))]


def distance_to_polygon(px, py, polygon):
    inside, best = False, float("inf")
    for i, (x1, y1) in enumerate(polygon):
        x2, y2 = polygon[(i + 1) % len(polygon)]
        if (y1 > py) != (y2 > py) and px < (x2 - x1) * (py - y1) / (y2 - y1) + x1:
            inside = not inside
        dx, dy = x2 - x1, y2 - y1
        t = max(0.0, min(1.0, ((px - x1) * dx + (py - y1) * dy) / (dx * dx + dy * dy)))
        best = min(best, math.hypot(px - x1 - t * dx, py - y1 - t * dy))
    return 0.0 if inside else best


def reachable(polygons, start, goal, radius, size=12.0):
    """Breadth-first search over a grid of disc centres `radius` clear of everything."""
    n = int(size / GRID_M)
    boxes = [(min(p[0] for p in q), max(p[0] for p in q), min(p[1] for p in q), max(p[1] for p in q)) for q in polygons]

    def free(i, j):
        x, y = (i + 0.5) * GRID_M, (j + 0.5) * GRID_M
        if min(x, y, size - x, size - y) < radius:
            return False
        for (x0, x1, y0, y1), polygon in zip(boxes, polygons):
            if x0 - radius <= x <= x1 + radius and y0 - radius <= y <= y1 + radius and \
                    distance_to_polygon(x, y, polygon) < radius:
                return False
        return True

    start_cell = (int(start[0] / GRID_M), int(start[1] / GRID_M))
    if not free(*start_cell):
        return False
    seen, queue = {start_cell}, deque([start_cell])
    while queue:
        i, j = queue.popleft()
        if math.hypot((i + 0.5) * GRID_M - goal[0], (j + 0.5) * GRID_M - goal[1]) < 0.15:
            return True
        for cell in ((i + 1, j), (i - 1, j), (i, j + 1), (i, j - 1)):
            if cell not in seen and 0 <= cell[0] < n and 0 <= cell[1] < n and free(*cell):
                seen.add(cell)
                queue.append(cell)
    return False


def random_world(index):
    rnd = random.Random(index)
    start, goal = (1.0, round(rnd.uniform(2, 10), 3)), (11.0, round(rnd.uniform(2, 10), 3))
    obstacles, polygons = [], []

    def add(cx, cy, sx, sy, yaw):
        polygon = rectangle(cx, cy, sx, sy, yaw)
        if distance_to_polygon(*start, polygon) < 0.45 or distance_to_polygon(*goal, polygon) < 0.45:
            return
        obstacles.append({"type": "box", "position_m": [round(cx, 3), round(cy, 3)],
                          "size_m": [round(sx, 3), round(sy, 3), 0.5], "yaw_deg": round(yaw, 1)})
        polygons.append(polygon)

    for _ in range(rnd.randint(3, 9)):
        kind, cx, cy = rnd.random(), rnd.uniform(2.5, 9.5), rnd.uniform(1.5, 10.5)
        if kind < 0.4:  # a wall
            add(cx, cy, rnd.uniform(1.5, 6), rnd.uniform(0.1, 0.3), rnd.choice([0, 90, rnd.uniform(0, 180)]))
        elif kind < 0.7:  # a box
            add(cx, cy, rnd.uniform(0.3, 1.5), rnd.uniform(0.3, 1.5), rnd.uniform(0, 90))
        else:  # a U in any orientation
            width, depth, yaw = rnd.uniform(1.0, 2.5), rnd.uniform(1.0, 2.5), rnd.choice([0, 90, 180, 270, rnd.uniform(0, 360)])
            c, s = math.cos(math.radians(yaw)), math.sin(math.radians(yaw))
            for x, y, sx, sy in ((depth / 2, 0, 0.2, width + 0.2), (0, width / 2, depth, 0.2), (0, -width / 2, depth, 0.2)):
                add(cx + c * x - s * y, cy + s * x + c * y, sx, sy, yaw)
    if rnd.random() < 0.3:
        # A ring round the goal with one gap, from far too narrow to wide.
        h, gap, side = rnd.uniform(0.7, 0.9), rnd.uniform(0.2, 1.2), rnd.randrange(4)
        for k in range(4):
            c, s = math.cos(k * math.pi / 2), math.sin(k * math.pi / 2)
            pieces = [(-h - 0.1, h + 0.1)] if k != side else [(-h - 0.1, -gap / 2), (gap / 2, h + 0.1)]
            for a, b in pieces:
                mid, length = (a + b) / 2, b - a
                x, y = h, mid  # the east wall of the ring, turned k quarters
                obstacles.append({"type": "box", "position_m": [round(goal[0] + c * x - s * y, 3), round(goal[1] + s * x + c * y, 3)],
                                  "size_m": [0.2, round(length, 3), 0.5], "yaw_deg": 90 * k})
                polygons.append(rectangle(goal[0] + c * x - s * y, goal[1] + s * x + c * y, 0.2, length, 90 * k))
    if reachable(polygons, start, goal, 0.36):
        expect = "completed"
    elif not reachable(polygons, start, goal, 0.2):
        expect = "unreachable"
    else:
        expect = "any"
    return {"version": 1, "name": f"random_trap_{index:04d}", "description": f"expect: {expect}",
            "workspace": {"min_m": [0, 0], "max_m": [12, 12], "walls": True},
            "robot": {"start": {"position_m": list(start), "yaw_deg": 0}},
            "fto": {"enabled": False},
            "mission": {"waypoints_m": [list(goal)], "loop": False, "laps": 1, "stuck_timeout_s": 400},
            "metrics": {"compare_with_fto_free": False}, "obstacles": obstacles}


def transformed(world, quarter_turns, mirror):
    lo, hi = world.get("workspace", {}).get("min_m", [0, 0]), world.get("workspace", {}).get("max_m", [12, 12])
    cx, cy = (lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2

    def point(p):
        x, y = p[0] - cx, p[1] - cy
        if mirror:
            y = -y
        for _ in range(quarter_turns):
            x, y = -y, x
        return [round(x + cx, 6), round(y + cy, 6)]

    def yaw(a):
        return (-a if mirror else a) + 90 * quarter_turns

    out = yaml.safe_load(yaml.safe_dump(world))
    out["name"] = f"{world['name']}_r{90 * quarter_turns}{'m' if mirror else ''}"
    start = out.setdefault("robot", {}).setdefault("start", {})
    start["position_m"] = point(start.get("position_m", [1, 1]))
    start["yaw_deg"] = yaw(start.get("yaw_deg", 0))
    out["mission"]["waypoints_m"] = [point(w) for w in out["mission"]["waypoints_m"]]
    metrics = out.setdefault("metrics", {})
    if "cross_section_point_m" in metrics:
        metrics["cross_section_point_m"] = point(metrics["cross_section_point_m"])
        if quarter_turns % 2:
            metrics["cross_section_axis"] = "y" if metrics.get("cross_section_axis", "x") == "x" else "x"
    for o in out.get("obstacles", []):
        if o["type"] != "box":
            raise SystemExit(f"{world['name']}: only box obstacles can be transformed")
        o["position_m"] = point(o["position_m"])
        o["yaw_deg"] = yaw(o.get("yaw_deg", 0))
    return out


def write(world, folder):
    path = f"{folder}/{world['name']}.yaml"
    with open(path, "w") as f:
        yaml.safe_dump(world, f, sort_keys=False)
    return path


def expectation(path):
    with open(path) as f:
        world = yaml.safe_load(f)
    text = world.get("description", "")
    if "expect: " in text:
        return world["name"], text.split("expect: ")[1].split()[0]
    return world["name"], "unreachable" if "unreachable" in text.lower() else "completed"


def main(argv):
    if len(argv) >= 4 and argv[0] == "random":
        count, seed, folder = int(argv[1]), int(argv[2]), argv[3]
        for i in range(seed, seed + count):
            write(random_world(i), folder)
    elif len(argv) >= 3 and argv[0] == "variants":
        for path in argv[2:]:
            with open(path) as f:
                world = yaml.safe_load(f)
            for mirror in (False, True):
                for turns in range(4):
                    if turns or mirror:
                        write(transformed(world, turns, mirror), argv[1])
    elif len(argv) >= 3 and argv[0] == "check":
        expected = dict(expectation(p) for p in argv[2:])
        misses = total = 0
        with open(argv[1]) as f:
            for row in csv.DictReader(f):
                name = row["scenario"]
                base = name.rsplit("_r", 1)[0] if name not in expected else name
                want = expected.get(name, expected.get(base, "any"))
                total += 1
                ok = int(row["collisions"]) == 0 and (want == "any" or row["status"] == want)
                if not ok:
                    misses += 1
                    print(f"MISS {name} ({row['avoider']}): {row['status']}, {row['collisions']} collisions, expected {want}")
        print(f"{total - misses} of {total} runs as expected")
        return 1 if misses else 0
    else:
        print(__doc__)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
