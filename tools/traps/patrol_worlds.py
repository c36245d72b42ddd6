#!/usr/bin/env python3
"""Patrol worlds protean was not tuned on: the mission must be kept in every one.

  patrol_worlds.py generate N SEED OUT   N seeded random patrol worlds, each written
                                         once per Table 1 timing (OUT/NAME_caseK.yaml,
                                         K = 1..8): 8 N files
  patrol_worlds.py check FEASIBLE.csv FTO.csv
                                         compares two `protean compare` tables: every
                                         world whose FTO-free run completed (feasible)
                                         must complete every FTO run with no collision;
                                         exit 1 on any miss

A world is a bounded workspace (8 to 16 m a side, with or without walls), a patrol
contour inside it (a rectangle or a convex polygon of 5 or 6 waypoints, 0.7 to 2 m from
the border, either way round), and two to six features met on the way, each of:

  pillar_on, pillar_beside, pillar_outside   a box on the contour, beside it (either
                                             side), or between it and the border
  u_on, u_beside                             a U across the contour or beside it, its
                                             pocket open toward the robot or away
  l_on, l_beside                             an L likewise
  dock                                       a U standing on the border, open inward,
                                             its arms across the contour
  corridor                                   two walls along an edge of the contour
                                             (or one wall and the border)
  block                                      (a kind of world) a solid block inside the
                                             contour: the patrol is a corridor round it

Obstacles keep 0.7 m from every waypoint, and leave no gap of 0.25 to 0.75 m between
each other or the border (a passage the robot's body fits but its clearance does not:
the avoider's known limit, which the random trap worlds test apart). Whether the mission
is feasible is decided by running it without FTOs (`check`), not here. Needs python3-yaml.

The whole study (about 10 minutes on two cores for 200 worlds):
  tools/traps/patrol_check.sh 200 0 runs/patrol
"""
import csv
import math
import os
import random
import sys

import yaml

# The eight timings of the paper's Table 1: (t_s range, t_a range) in seconds.
TABLE1_CASES = [((2, 20), (0.3, 2.5)), ((0, 15), (0.3, 2.5)), ((0, 10), (0.3, 2.5)), ((0, 7), (0.3, 2.5)),
                ((2, 20), (0.3, 5)), ((0, 15), (0.3, 5)), ((0, 10), (0.3, 5)), ((0, 7), (0.3, 5))]
WALL_M = 0.2          # thickness of the walls of U's, L's, docks and corridors
WAYPOINT_ROOM_M = 0.7  # obstacles keep this far from every waypoint
# No gap between two obstacles, or an obstacle and the border, in this range: a passage
# the body (0.31 m wide) fits but the avoider's clearance (2 x 0.3 m) does not is the
# avoider's known limit (docs/controllers.md, "Known limits"), met on purpose by the random
# trap worlds (expect: any), not a test of whether FTOs keep the mission.
GAP_M = (0.25, 0.75)
FEATURES = ["pillar_on", "pillar_beside", "pillar_outside", "u_on", "u_beside", "l_on", "l_beside", "dock", "corridor"]


def box_polygon(cx, cy, sx, sy, yaw_deg):
    c, s = math.cos(math.radians(yaw_deg)), math.sin(math.radians(yaw_deg))
    return [(cx + c * dx - s * dy, cy + s * dx + c * dy)
            for dx, dy in ((-sx / 2, -sy / 2), (sx / 2, -sy / 2), (sx / 2, sy / 2), (-sx / 2, sy / 2))]


def distance_point_segment(p, a, b):
    dx, dy = b[0] - a[0], b[1] - a[1]
    t = max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (dx * dx + dy * dy)))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)


def distance_to_polygon(p, polygon):
    inside, best = False, float("inf")
    for i, a in enumerate(polygon):
        b = polygon[(i + 1) % len(polygon)]
        if (a[1] > p[1]) != (b[1] > p[1]) and p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0]:
            inside = not inside
        best = min(best, distance_point_segment(p, a, b))
    return 0.0 if inside else best


def polygon_distance(a, b):
    """Distance between two convex polygons' outlines (0 when they overlap)."""
    if any(distance_to_polygon(p, b) == 0.0 for p in a) or any(distance_to_polygon(p, a) == 0.0 for p in b):
        return 0.0
    best = float("inf")
    for first, second in ((a, b), (b, a)):
        for p in first:
            for i, q in enumerate(second):
                best = min(best, distance_point_segment(p, q, second[(i + 1) % len(second)]))
    return best


class World:
    """One patrol world being built: workspace, contour, obstacles."""

    def __init__(self, rnd, index):
        self.rnd, self.index = rnd, index
        self.width = rnd.choice([8, 9, 10, 11, 12, 12, 13, 14, 16])
        self.height = rnd.choice([8, 9, 10, 11, 12, 12, 13, 14, 16])
        self.walls = rnd.random() < 0.4
        self.obstacles, self.polygons, self.features = [], [], []
        self.waypoints = self.make_contour()

    def make_contour(self):
        rnd, w, h = self.rnd, self.width, self.height
        if rnd.random() < 0.7:
            left, right = rnd.uniform(0.7, 2.0), rnd.uniform(0.7, 2.0)
            bottom, top = rnd.uniform(0.7, 2.0), rnd.uniform(0.7, 2.0)
            points = [(left, bottom), (left, h - top), (w - right, h - top), (w - right, bottom)]  # clockwise
        else:
            # A convex polygon: points on an ellipse at spread angles, kept 0.7 m inside.
            n = rnd.choice([5, 6])
            cx, cy, rx, ry = w / 2, h / 2, w / 2 - rnd.uniform(0.7, 2.0), h / 2 - rnd.uniform(0.7, 2.0)
            start = rnd.uniform(0, 2 * math.pi)
            angles = [start + 2 * math.pi * (k + rnd.uniform(-0.2, 0.2)) / n for k in range(n)]
            points = [(cx + rx * math.cos(a), cy + ry * math.sin(a)) for a in angles]  # counter-clockwise
        if rnd.random() < 0.5:
            points.reverse()
        return [(round(x, 3), round(y, 3)) for x, y in points]

    def edges(self):
        n = len(self.waypoints)
        return [(self.waypoints[i], self.waypoints[(i + 1) % n]) for i in range(n)]

    def interior_sign(self):
        """+1 when the interior is on the left of the direction of travel."""
        area = 0.0
        for (x1, y1), (x2, y2) in self.edges():
            area += x1 * y2 - x2 * y1
        return 1 if area > 0 else -1

    def inside_distance(self, p):
        return min(p[0], p[1], self.width - p[0], self.height - p[1])

    def add_box(self, cx, cy, sx, sy, yaw, name, touch_border=False, group=()):
        """Adds a box if it keeps clear of the waypoints, inside the workspace, and leaves
        no passage the robot's body fits but its clearance does not (see GAP_M)."""
        polygon = box_polygon(cx, cy, sx, sy, yaw)
        if any(distance_to_polygon(wp, polygon) < WAYPOINT_ROOM_M for wp in self.waypoints):
            return False
        border_gap = min(self.inside_distance(p) for p in polygon)
        if border_gap < (-1e-6 if touch_border else 0.0) or GAP_M[0] < border_gap < GAP_M[1]:
            return False
        for k, other in enumerate(self.polygons):
            if k not in group and GAP_M[0] < polygon_distance(polygon, other) < GAP_M[1]:
                return False
        return self.add_polygon_box(cx, cy, sx, sy, yaw, name, polygon)

    def add_polygon_box(self, cx, cy, sx, sy, yaw, name, polygon):
        self.obstacles.append({"type": "box", "name": name, "position_m": [round(cx, 3), round(cy, 3)],
                               "size_m": [round(sx, 3), round(sy, 3), 0.5], "yaw_deg": round(yaw, 2)})
        self.polygons.append(polygon)
        return True

    def add_group(self, boxes, name, touch_border=False):
        """Adds all the boxes (cx, cy, sx, sy, yaw) of one feature, or none of them."""
        saved = (len(self.obstacles), len(self.polygons))
        for k, (cx, cy, sx, sy, yaw) in enumerate(boxes):
            # The walls of one feature meet each other: no gap between them to judge.
            group = range(saved[1], len(self.polygons))
            if not self.add_box(cx, cy, sx, sy, yaw, f"{name} {k + 1}", touch_border, group):
                del self.obstacles[saved[0]:]
                del self.polygons[saved[1]:]
                return False
        return True

    def place_feature(self, kind):
        rnd = self.rnd
        (ax, ay), (bx, by) = rnd.choice(self.edges())
        length = math.hypot(bx - ax, by - ay)
        if length < 3.4:
            return False
        tx, ty = (bx - ax) / length, (by - ay) / length   # along the travel
        nx, ny = -ty, tx                                   # left of the travel
        inward = self.interior_sign()                      # +1: the interior is on the left
        s = rnd.uniform(1.7, length - 1.7)
        px, py = ax + s * tx, ay + s * ty
        yaw = math.degrees(math.atan2(ty, tx))

        def at(along, left):  # a point in the edge's frame
            return px + along * tx + left * nx, py + along * ty + left * ny

        if kind.startswith("pillar"):
            size = rnd.uniform(0.2, 0.6)
            if kind == "pillar_on":
                left = rnd.uniform(-0.15, 0.15)
            elif kind == "pillar_beside":
                left = rnd.choice([-1, 1]) * rnd.uniform(0.5, 1.1)
            else:  # between the contour and the border, on the outer side
                left = -inward * rnd.uniform(0.35, 1.2)
            cx, cy = at(0.0, left)
            return self.add_box(cx, cy, size, rnd.uniform(0.2, 0.6), yaw + rnd.uniform(0, 90), kind)
        if kind in ("u_on", "u_beside"):
            pocket, depth = rnd.uniform(1.0, 2.0), rnd.uniform(0.8, 2.0)
            if kind == "u_on":
                # The pocket's axis along the contour, the back wall across it; open toward
                # the robot as it comes (-1) or away (+1).
                facing = rnd.choice([-1, 1])
                left = rnd.uniform(-0.4, 0.4)
                boxes = [(*at(-facing * depth / 2, left), WALL_M, pocket + 2 * WALL_M, yaw)]
                for side in (-1, 1):
                    boxes.append((*at(0.0, left + side * (pocket + WALL_M) / 2), depth, WALL_M, yaw))
            else:
                # Beside the contour, its axis across it, open toward the contour or away.
                side = rnd.choice([-1, 1])
                mouth = rnd.uniform(0.45, 1.0)
                near, far, centre = side * mouth, side * (mouth + depth), side * (mouth + depth / 2)
                back = far if rnd.random() < 0.5 else near
                boxes = [(*at(0.0, back), pocket + 2 * WALL_M, WALL_M, yaw)]
                for a in (-1, 1):
                    boxes.append((*at(a * (pocket + WALL_M) / 2, centre), WALL_M, depth, yaw))
            return self.add_group(boxes, kind)
        if kind in ("l_on", "l_beside"):
            arm_b = rnd.uniform(0.8, 2.0)
            along = rnd.choice([-1, 1])  # the arm along the contour: -1 toward the robot as it comes
            if kind == "l_on":
                # The arm across the contour crosses it; the corner on one side of it.
                across = rnd.choice([-1, 1])
                corner = -across * rnd.uniform(0.4, 1.0)
                arm_a = abs(corner) + rnd.uniform(0.5, 1.6)
            else:
                # Beside: the corner off the contour, the arm across going away from it.
                corner = rnd.choice([-1, 1]) * rnd.uniform(0.6, 1.2)
                across = 1 if corner > 0 else -1
                arm_a = rnd.uniform(0.8, 2.0)
            boxes = [(*at(0.0, corner + across * arm_a / 2), WALL_M, arm_a, yaw),
                     (*at(along * arm_b / 2, corner), arm_b, WALL_M, yaw)]
            return self.add_group(boxes, kind)
        if kind == "dock":
            # A U standing on the border beyond this edge, open toward the interior, deep
            # enough that its arms cross the contour.
            outward = -inward
            ox, oy = at(0.0, 0.0)
            room = 0.0
            for step in range(1, 400):
                q = at(0.0, outward * step * 0.01)
                if self.inside_distance(q) <= 0.0:
                    room = step * 0.01
                    break
            if room == 0.0 or room > 2.5:
                return False
            pocket = rnd.uniform(1.0, 1.8)
            depth = room + rnd.uniform(0.3, 0.9)
            back = outward * (room - WALL_M / 2)
            centre = outward * (room - depth / 2)
            boxes = [(*at(0.0, back), pocket + 2 * WALL_M, WALL_M, yaw)]
            for a in (-1, 1):
                boxes.append((*at(a * (pocket + WALL_M) / 2, centre), WALL_M, depth - WALL_M, yaw))
            return self.add_group(boxes, kind, touch_border=True)
        if kind == "corridor":
            width, run = rnd.uniform(1.0, 2.0), rnd.uniform(2.0, min(5.0, length - 1.8))
            boxes = []
            for side in (-1, 1):
                left = side * (width + WALL_M) / 2
                cx, cy = at(0.0, left)
                corners = box_polygon(cx, cy, run, WALL_M, yaw)
                if min(self.inside_distance(p) for p in corners) >= 0.05:
                    boxes.append((cx, cy, run, WALL_M, yaw))
            return bool(boxes) and self.add_group(boxes, kind)
        raise ValueError(kind)

    def make_block(self):
        """A solid block inside the contour, leaving a corridor round it."""
        xs, ys = [p[0] for p in self.waypoints], [p[1] for p in self.waypoints]
        if len(self.waypoints) != 4:
            return False
        lo_x, hi_x, lo_y, hi_y = min(xs), max(xs), min(ys), max(ys)
        gap = self.rnd.uniform(0.7, 1.0)  # from the contour to the block
        sx, sy = hi_x - lo_x - 2 * gap, hi_y - lo_y - 2 * gap
        if sx < 1.0 or sy < 1.0:
            return False
        cx, cy = (lo_x + hi_x) / 2, (lo_y + hi_y) / 2
        return self.add_box(cx, cy, sx, sy, 0.0, "block")

    def build(self):
        if self.rnd.random() < 0.1 and self.make_block():
            self.features.append("block")
            self.walls = True
        wanted = self.rnd.randint(2, 6)
        for _ in range(60):
            if len(self.features) >= wanted:
                break
            kind = self.rnd.choice(FEATURES)
            if self.place_feature(kind):
                self.features.append(kind)
        return self

    def scenario(self, case):
        (ts, ta) = TABLE1_CASES[case - 1]
        rnd = random.Random(self.index * 7919 + 1)
        seed = [round(rnd.uniform(0.05, 0.95), 6), round(rnd.uniform(0.05, 0.95), 6)]
        first, second = self.waypoints[0], self.waypoints[1]
        name = f"patrol_{self.index:04d}_case{case}"
        return {
            "version": 1, "name": name,
            "description": f"generated patrol world {self.index}: {', '.join(self.features) or 'open'}; "
                           f"walls {'on' if self.walls else 'off'}; Table 1 case {case}",
            "workspace": {"min_m": [0, 0], "max_m": [self.width, self.height], "walls": self.walls},
            "physics": {"physics_hz": 120},
            "robot": {"start": {"position_m": list(first),
                                "yaw_deg": round(math.degrees(math.atan2(second[1] - first[1], second[0] - first[0])), 2)}},
            "fto": {"enabled": True, "source": "cat_map", "seed_xy": seed, "t_s_range_s": list(ts), "t_a_range_s": list(ta)},
            "mission": {"waypoints_m": [list(p) for p in self.waypoints], "loop": True, "laps": 2, "stuck_timeout_s": 120},
            "metrics": {"cross_section_point_m": [round((first[0] + second[0]) / 2, 3), round((first[1] + second[1]) / 2, 3)],
                        "cross_section_axis": "y" if abs(second[0] - first[0]) < abs(second[1] - first[1]) else "x",
                        "compare_with_fto_free": False},
            "output": {"render": False},
            "obstacles": self.obstacles,
        }


def generate(count, seed, folder):
    os.makedirs(folder, exist_ok=True)
    paths = []
    for index in range(seed, seed + count):
        world = World(random.Random(index), index).build()
        for case in range(1, 9):
            path = f"{folder}/patrol_{index:04d}_case{case}.yaml"
            with open(path, "w") as f:
                yaml.safe_dump(world.scenario(case), f, sort_keys=False)
            paths.append(path)
    return paths


def world_of(name):
    return name.rsplit("_case", 1)[0]


def read_table(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def check(feasible_csv, fto_csv):
    feasible, infeasible = set(), {}
    for row in read_table(feasible_csv):
        world = world_of(row["scenario"])
        if row["status"] == "completed" and int(row["collisions"]) == 0:
            feasible.add(world)
        else:
            infeasible[world] = f"{row['status']}, {row['collisions']} collisions"
    rows = read_table(fto_csv)
    misses, by_case, by_status = [], {}, {}
    for row in rows:
        world = world_of(row["scenario"])
        if world not in feasible:
            continue
        case = row["scenario"].rsplit("_case", 1)[1]
        ok = row["status"] == "completed" and int(row["collisions"]) == 0
        total, failed = by_case.get(case, (0, 0))
        by_case[case] = (total + 1, failed + (0 if ok else 1))
        if not ok:
            by_status[row["status"]] = by_status.get(row["status"], 0) + 1
            misses.append(f"MISS {row['scenario']}: {row['status']}, {row['collisions']} collisions: {row['message']}")
    for line in misses:
        print(line)
    for world, why in sorted(infeasible.items()):
        print(f"infeasible without FTOs (not counted): {world}: {why}")
    runs = sum(t for t, _ in by_case.values())
    print(f"{len(feasible)} feasible worlds of {len(feasible) + len(infeasible)}; "
          f"{runs - len(misses)} of {runs} FTO runs completed with no collision")
    for case in sorted(by_case):
        total, failed = by_case[case]
        print(f"  case {case}: {total - failed} of {total}")
    if by_status:
        print("  misses by status: " + ", ".join(f"{k} {v}" for k, v in sorted(by_status.items())))
    return 1 if misses else 0


def main(argv):
    if len(argv) == 4 and argv[0] == "generate":
        generate(int(argv[1]), int(argv[2]), argv[3])
        return 0
    if len(argv) == 3 and argv[0] == "check":
        return check(argv[1], argv[2])
    print(__doc__)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
