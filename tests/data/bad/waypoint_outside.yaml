# expect: waypoint_outside.yaml:3:16: | mission.waypoints_m | waypoint 1
mission:
  waypoints_m: [[1, 1], [13, 1]]
version: 1
