#include "sim/scenario/scenario_schema.hpp"

#include <array>
#include <cmath>
#include <limits>

#include "controllers/fto/fto_source.hpp"
#include "controllers/fto/keyed_source.hpp"
#include "controllers/geometry/polygon.hpp"
#include "sim/text/number_format.hpp"

namespace protean::sim::scenario {

namespace {

using controllers::BugConfig;
using controllers::ControllerConfig;
using controllers::FtoConfig;
using controllers::FtoPlacement;
using controllers::FtoSourceKind;
using controllers::MissionConfig;
using controllers::ScriptedFtoConfig;
using controllers::StrategyConfig;
using controllers::TangentBugConfig;
using controllers::TeamConfig;

constexpr std::int64_t kMaxRateHz = 100000;
constexpr std::int64_t kMaxInt = std::numeric_limits<std::int64_t>::max();

std::string pair_text(const Eigen::Vector2d& p) {
  return "[" + format_number(p.x()) + ", " + format_number(p.y()) + "]";
}

void check_range_pair(FieldVisitor& v, std::string_view key, const Eigen::Vector2d& range) {
  if (range.x() > range.y()) v.fail(key, "[min, max] with min <= max", pair_text(range));
}

bool inside(const WorkspaceConfig& w, const Eigen::Vector2d& p) {
  return p.x() >= w.min_m.x() && p.x() <= w.max_m.x() && p.y() >= w.min_m.y() && p.y() <= w.max_m.y();
}

std::string workspace_text(const WorkspaceConfig& w) {
  return "a point inside the workspace " + pair_text(w.min_m) + " to " + pair_text(w.max_m);
}

void describe_workspace(FieldVisitor& v, WorkspaceConfig& w) {
  v.vec2("min_m", w.min_m, any_number(), "lower-left corner [x, y] (m)");
  v.vec2("max_m", w.max_m, any_number(), "upper-right corner [x, y] (m)");
  v.boolean("walls", w.walls,
            "the border is a real wall just outside the rectangle (0.2 m thick, 0.5 m high): sensed, solid");
  v.boolean("fence", w.fence,
            "the avoider knows the border: without walls it senses it as a wall all the same (a virtual fence in its "
            "rays), and it never goes round an obstacle by a gap to the border too narrow for its clearance, nor "
            "follows the border round the room; false: the border is only where a run that leaves ends as "
            "left_workspace");
  if (w.min_m.x() >= w.max_m.x() || w.min_m.y() >= w.max_m.y()) {
    v.fail("max_m", "a corner above and right of min_m " + pair_text(w.min_m), pair_text(w.max_m));
  }
}

void describe_patch(FieldVisitor& v, FrictionPatchConfig& p) {
  v.text("name", p.name, "label for plots and logs");
  v.require_next();
  v.vec2("min_m", p.min_m, any_number(), "lower-left corner [x, y] (m)");
  v.require_next();
  v.vec2("max_m", p.max_m, any_number(), "upper-right corner [x, y] (m)");
  v.require_next();
  v.number("friction", p.friction, between(0.0, 10.0), "Coulomb coefficient of the ground here");
  if (p.min_m.x() >= p.max_m.x() || p.min_m.y() >= p.max_m.y()) {
    v.fail("max_m", "a corner above and right of min_m " + pair_text(p.min_m), pair_text(p.max_m));
  }
}

void describe_ground(FieldVisitor& v, GroundConfig& g) {
  v.number("friction", g.friction, between(0.0, 10.0), "Coulomb coefficient of the ground");
  v.number("rolling_friction", g.rolling_friction, between(0.0, 1.0),
           "Bullet rolling-friction coefficient of the ground");
  v.list_of("patches", "rectangles of the ground with their own friction; later ones win", g.patches, describe_patch, 0,
            1000);
}

constexpr std::array<std::pair<ObstacleType, std::string_view>, 3> kObstacleTypes{
    {{ObstacleType::box, "box"}, {ObstacleType::prism, "prism"}, {ObstacleType::mesh, "mesh"}}};

void describe_obstacle(FieldVisitor& v, ObstacleConfig& o) {
  v.require_next();
  v.enumeration("type", o.type, kObstacleTypes, "box, prism (extruded polygon) or mesh (OBJ file)");
  v.text("name", o.name, "label for plots and logs");
  v.vec2("position_m", o.position_m, any_number(),
         "box and prism: centre of the footprint frame [x, y]; mesh: where the OBJ origin goes (m)");
  v.number("yaw_deg", o.yaw_deg, between(-3600.0, 3600.0), "rotation about z (deg)");
  const bool all = v.wants_all_variants();
  if (all || o.type == ObstacleType::box) {
    if (!all) v.require_next();
    v.vec3("size_m", o.size_m, positive(), "box: full extents [x, y, z] (m)");
  }
  if (all || o.type == ObstacleType::prism) {
    if (!all) v.require_next();
    v.points("polygon_m", o.polygon_m, 3, 10000,
             "prism: outline in its own frame, convex or not, no self-crossing (m)");
    v.number("height_m", o.height_m, positive(), "prism: extrusion height (m)");
    if (!all && !controllers::geometry::is_simple(o.polygon_m)) {
      v.fail("polygon_m", "a simple outline (no repeated vertex, no crossing edges)",
             std::to_string(o.polygon_m.size()) + " vertices that cross or repeat");
    }
  }
  if (all || o.type == ObstacleType::mesh) {
    if (!all) v.require_next();
    v.file("file", o.mesh_file, "mesh: Wavefront OBJ file, z up, in metres before scaling");
    v.number("scale", o.mesh_scale, positive(), "mesh: uniform scale");
  }
}

constexpr std::array<std::pair<EngineKind, std::string_view>, 2> kEngines{
    {{EngineKind::bullet, "bullet"}, {EngineKind::kinematic, "kinematic"}}};

void describe_physics(FieldVisitor& v, PhysicsConfig& p) {
  v.enumeration("engine", p.engine, kEngines,
                "bullet (the multibody robot on wheel torques: friction, slip) or kinematic (the paper's "
                "idealised unicycle, 2D rays against obstacle outlines; docs/physics.md \"Engines\")");
  v.integer("physics_hz", p.physics_hz, 60, kMaxRateHz,
            "fixed physics step rate (Hz); 240 or more for the small wheels");
  v.integer("solver_iterations", p.solver_iterations, 1, 1000, "Bullet constraint-solver iterations");
  v.number("gravity_mps2", p.gravity_mps2, positive(), "gravity, pointing down (m/s^2)");
  v.number("max_speed_mps", p.max_speed_mps, positive(), "a robot body faster than this is a physics blow-up (m/s)");
}

void describe_motor(FieldVisitor& v, MotorConfig& m) {
  v.optional_number("torque_limit_nm", m.torque_limit_nm, positive(),
                    "wheel torque saturation (N m); null: the URDF joint effort");
  v.optional_number("max_wheel_speed_radps", m.max_wheel_speed_radps, positive(),
                    "wheel speed target clamp (rad/s); null: the URDF joint velocity");
  v.number("bandwidth_hz", m.bandwidth_hz, {0.0, 100.0, true, false},
           "speed-loop crossover with the wheel on the ground (Hz): kp and ki follow from it, the wheel's "
           "inertia and the physics step (lowered where a slipping wheel would overshoot)");
  v.optional_number("kp_nm_per_radps", m.kp_nm_per_radps, positive(),
                    "PI proportional gain (N m per rad/s); null: designed from bandwidth_hz");
  v.optional_number("ki_nm_per_rad", m.ki_nm_per_rad, non_negative(),
                    "PI integral gain (N m per rad); null: designed from bandwidth_hz");
  v.number("runaway_window_s", m.runaway_window_s, positive(),
           "a wheel this long far faster than its target with the torque saturated ends the run as motor_error (s)");
}

void describe_contact(FieldVisitor& v, RobotContactConfig& c) {
  v.number("wheel_longitudinal_friction", c.wheel_longitudinal_friction, between(0.0, 10.0),
           "wheel coefficient along the rolling direction (times the ground's)");
  v.number("wheel_lateral_friction", c.wheel_lateral_friction, between(0.0, 10.0),
           "wheel coefficient along the axle (times the ground's): how a turn slides");
  v.number("wheel_rolling_friction", c.wheel_rolling_friction, between(0.0, 1.0), "wheel rolling-friction coefficient");
  v.number("caster_friction", c.caster_friction, between(0.0, 10.0),
           "caster coefficient (times the ground's); near zero for a passive caster");
}

void describe_robot(FieldVisitor& v, RobotConfig& r) {
  v.file("urdf", r.urdf_file, "robot description (URDF)");
  v.section("start", "start pose", [&](FieldVisitor& s) {
    s.vec2("position_m", r.start_position_m, any_number(), "chassis centre [x, y] (m)");
    s.number("yaw_deg", r.start_yaw_deg, between(-3600.0, 3600.0), "heading, 0 along +x (deg)");
  });
  v.section("motor", "wheel motors: PI speed loop with torque saturation",
            [&](FieldVisitor& s) { describe_motor(s, r.motor); });
  v.section("contact", "friction of the robot's parts", [&](FieldVisitor& s) { describe_contact(s, r.contact); });
  v.optional_number("chassis_mass_kg", r.chassis_mass_kg, positive(), "chassis mass (kg); null: the URDF's");
  v.vec3("chassis_com_offset_m", r.chassis_com_offset_m, between(-1.0, 1.0),
         "shift of the chassis centre of mass from the URDF's, chassis frame (m)");
  v.optional_number("wheel_radius_m", r.wheel_radius_m, between(0.005, 1.0),
                    "driven-wheel radius (m); null: the URDF's");
  v.text("left_wheel_joint", r.left_wheel_joint,
         "URDF joint of the left driven wheel; empty: found by joint type and axle direction");
  v.text("right_wheel_joint", r.right_wheel_joint, "URDF joint of the right driven wheel; empty: found");
  v.directories("package_paths", r.package_paths,
                "folders in which package://NAME/... mesh URIs are found (NAME/... inside them, or ... when the "
                "folder is named NAME)");
}

void describe_sensor(FieldVisitor& v, RangeSensorConfig& s) {
  v.integer("ray_count", s.ray_count, 1, kMaxRayCount, "rays spread evenly over the field of view");
  v.number("fov_deg", s.fov_deg, {0.0, 360.0, true, false}, "field of view, centred ahead (deg)");
  v.number("min_range_m", s.min_range_m, non_negative(), "closer hits read as this (m)");
  v.number("max_range_m", s.max_range_m, {0.0, 100.0, true, false}, "no hit reads as this (m)");
  v.integer("rate_hz", s.rate_hz, 1, kMaxRateHz, "scan rate; divides physics.physics_hz (Hz)");
  v.vec3("mount_position_m", s.mount_position_m, between(-2.0, 2.0), "in the chassis frame (m)");
  v.number("mount_yaw_deg", s.mount_yaw_deg, between(-360.0, 360.0), "in the chassis frame (deg)");
  v.number("noise_stddev_m", s.noise_stddev_m, non_negative(), "seeded Gaussian range noise (m)");
  if (s.min_range_m >= s.max_range_m) {
    v.fail("min_range_m", "less than max_range_m (" + format_number(s.max_range_m) + ")", format_number(s.min_range_m));
  }
}

void describe_tangent_bug(FieldVisitor& v, TangentBugConfig& t) {
  v.number("clearance_m", t.clearance_m, positive(), "distance kept from obstacles: robot radius + margin (m)");
  v.number("follow_gain", t.follow_gain, positive(),
           "heading correction per metre of following-distance error (rad/m)");
  v.number("leave_margin_m", t.leave_margin_m, non_negative(),
           "leave boundary following when d_reach < d_followed - margin (m)");
}

void describe_bug(FieldVisitor& v, BugConfig& b) {
  v.number("clearance_m", b.clearance_m, positive(), "distance kept while following (m)");
  v.number("follow_gain", b.follow_gain, positive(),
           "heading correction per metre of following-distance error (rad/m)");
}

void describe_controller(FieldVisitor& v, ControllerConfig& c) {
  v.text("avoider", c.avoider, "registered avoider: tangent_bug, bug0, bug2, go_to_goal, or a plugin's");
  v.integer("rate_hz", c.rate_hz, 1, kMaxRateHz, "control rate; divides physics.physics_hz (Hz)");
  v.number("cruise_speed_mps", c.cruise_speed_mps, {0.0, 5.0, true, false}, "forward speed (m/s)");
  v.number("max_yaw_rate_degps", c.max_yaw_rate_degps, {0.0, 3600.0, true, false}, "yaw-rate limit (deg/s)");
  v.number("max_accel_mps2", c.max_accel_mps2, positive(), "forward acceleration limit (m/s^2)");
  v.number("max_yaw_accel_degps2", c.max_yaw_accel_degps2, positive(), "yaw acceleration limit (deg/s^2)");
  v.number("heading_gain", c.heading_gain, positive(), "yaw rate per radian of heading error (1/s)");
  v.section("tangent_bug", "TangentBug settings", [&](FieldVisitor& s) { describe_tangent_bug(s, c.tangent_bug); });
  v.section("bug", "Bug0 and Bug2 settings", [&](FieldVisitor& s) { describe_bug(s, c.bug); });
  v.texts("filters", c.filters,
          "the sensor-filter chain between the sensor and the avoider, in order, by name: fto_injector (the paper's "
          "FTOs) and any filter a --plugin registers");
  v.number_map("params", c.params, "free numeric parameters handed to plugin avoiders and filters");
}

void describe_scripted_fto(FieldVisitor& v, ScriptedFtoConfig& f) {
  v.require_next();
  v.points("polygon_m", f.polygon_m, 3, 10000, "outline in the world frame (m)");
  v.number("start_s", f.start_s, non_negative(), "absolute activation time (s)");
  v.number("active_s", f.active_s, positive(), "how long it stays active (s)");
}

constexpr std::array<std::pair<FtoSourceKind, std::string_view>, 5> kFtoSources{
    {{FtoSourceKind::cat_map, "cat_map"},
     {FtoSourceKind::cat_map_lattice, "cat_map_lattice"},
     {FtoSourceKind::mt19937, "mt19937"},
     {FtoSourceKind::keyed, "keyed"},
     {FtoSourceKind::scripted, "scripted"}}};

constexpr std::array<std::pair<FtoPlacement, std::string_view>, 2> kFtoPlacements{
    {{FtoPlacement::offset, "offset"}, {FtoPlacement::centred, "centred"}}};
constexpr std::array<std::pair<controllers::FtoTieRule, std::string_view>, 4> kFtoTieRules{
    {{controllers::FtoTieRule::source, "source"},
     {controllers::FtoTieRule::left, "left"},
     {controllers::FtoTieRule::right, "right"},
     {controllers::FtoTieRule::alternate, "alternate"}}};
constexpr std::array<std::pair<controllers::FtoFrame, std::string_view>, 2> kFtoFrames{
    {{controllers::FtoFrame::world, "world"}, {controllers::FtoFrame::robot, "robot"}}};
constexpr std::array<std::pair<controllers::FtoDodgeFit, std::string_view>, 3> kFtoDodgeFits{
    {{controllers::FtoDodgeFit::other_side, "other_side"},
     {controllers::FtoDodgeFit::shorten, "shorten"},
     {controllers::FtoDodgeFit::ignore, "ignore"}}};
constexpr std::array<std::pair<controllers::FtoDodgeRoom, std::string_view>, 2> kFtoDodgeRooms{
    {{controllers::FtoDodgeRoom::border_and_sensed, "border_and_sensed"},
     {controllers::FtoDodgeRoom::border, "border"}}};

void describe_fto(FieldVisitor& v, FtoConfig& f) {
  v.boolean("enabled", f.enabled, "inject fictive-temporary obstacles");
  v.enumeration("source", f.source, kFtoSources,
                "cat_map (paper, IEEE doubles), cat_map_lattice (exact integer map), mt19937 "
                "(non-chaotic baseline, uses seed), keyed (libsodium's ChaCha20 stream under key_hex, uses seed: "
                "unpredictable without the key), scripted (fixed FTOs below)");
  v.vec2("seed_xy", f.seed_xy, open_unit_interval(), "cat-map initial state [x0, y0] in (0, 1)");
  v.text("key_hex", f.key_hex,
         "keyed source: the 32-byte key as 64 hex digits; empty: 32 zero bytes, a public key for studies (a "
         "deployment sets its own secret one)");
  v.vec2("t_s_range_s", f.t_s_range_s, non_negative(), "[t_s,min, t_s,max]: wait before each FTO (s)");
  v.vec2("t_a_range_s", f.t_a_range_s, positive(), "[t_a,min, t_a,max]: how long each stays (s)");
  v.optional_number("appear_distance_m", f.appear_distance_m, positive(),
                    "segment centre ahead of the robot, at most sensor.max_range_m (m); null: the sensor's range, "
                    "where an obstacle enters the field of view");
  v.number("thickness_m", f.thickness_m, positive(), "thickness of the thin rectangle (m)");
  v.enumeration("placement", f.placement, kFtoPlacements,
                "centred: the paper's, the segment's centre on the heading, the tie between its ends broken by "
                "tie_rule; offset: the same with tie_rule source (earlier files)");
  v.enumeration("tie_rule", f.tie_rule, kFtoTieRules,
                "which end the avoider is led to: source (the side drawn with the times: chaotic), left, right, "
                "alternate");
  v.number("side_offset_m", f.side_offset_m, non_negative(),
           "sideways nudge of the segment away from the chosen side that breaks the tie: about one ray spacing "
           "at the range (m)");
  v.number("tie_tilt_deg", f.tie_tilt_deg, between(0.0, 45.0),
           "turn of the segment about its centre that puts the chosen end farther ahead: with a segment longer "
           "than the sensor sees, the ends the avoider finds are where it leaves the range, and the one farther "
           "ahead is nearer the goal (deg)");
  v.enumeration("frame", f.frame, kFtoFrames,
                "world: fixed where it appeared; robot: carried along with the robot's position while active");
  v.optional_number("length_speed_mps", f.length_speed_mps, positive(),
                    "v in the length l = 2 v t_a (m/s); null: controller.cruise_speed_mps");
  v.enumeration("dodge_fit", f.dodge_fit, kFtoDodgeFits,
                "when the drawn dodge would take the robot within its clearance and dodge_margin_m of what "
                "dodge_room names: other_side (the other side if that fits whole, else the side with more room, "
                "shortened), shorten (the drawn side, shortened), ignore; an FTO that fits nowhere at the shortest "
                "length the ranges draw does not appear");
  v.enumeration("dodge_room", f.dodge_room, kFtoDodgeRooms,
                "what a dodge keeps clear of: border_and_sensed (the workspace's border and every real obstacle the "
                "robot has sensed so far, remembered on a 0.1 m grid) or border");
  v.number("dodge_margin_m", f.dodge_margin_m, non_negative(), "room a dodge keeps beyond the avoider's clearance (m)");
  v.boolean("hold_while_avoiding", f.hold_while_avoiding,
            "no FTO appears while the avoider is going round a real obstacle (it says so, as the built-in ones do "
            "when not in motion to goal, with no FTO active then): its time passes unused");
  v.optional_number("hold_after_no_progress_s", f.hold_after_no_progress_s, positive(),
                    "nor once the mission has not come nearer its waypoint for this long (s); null: never");
  v.list_of("scripted", "fixed FTOs, used when source is scripted", f.scripted, describe_scripted_fto, 0, 10000);
  check_range_pair(v, "t_s_range_s", f.t_s_range_s);
  check_range_pair(v, "t_a_range_s", f.t_a_range_s);
  const bool cat_map = f.source == FtoSourceKind::cat_map || f.source == FtoSourceKind::cat_map_lattice;
  if (cat_map && f.enabled && !v.wants_all_variants()) {
    // Seeds with small denominators sit on short exact orbits: the "chaotic" times repeat.
    const auto period = controllers::cat_map_cycle_length(f.seed_xy, f.source == FtoSourceKind::cat_map_lattice);
    if (period) {
      v.fail("seed_xy", "a seed off the cat map's short periodic orbits (e.g. [0.18, 0.35])",
             pair_text(f.seed_xy) + ", on an orbit of period " + std::to_string(*period));
    }
  }
  if (!controllers::parse_fto_key(f.key_hex)) {
    v.fail("key_hex", "64 hex digits (a 32-byte key) or empty", "'" + f.key_hex + "'");
  }
  if (f.source == FtoSourceKind::scripted && f.scripted.empty() && f.enabled) {
    v.fail("scripted", "at least one scripted FTO when source is scripted", "none");
  }
}

void describe_team_robot(FieldVisitor& v, controllers::TeamRobotConfig& r) {
  v.file("urdf", r.urdf_file, "its robot description (URDF); empty: robot.urdf");
  v.points("start_position_m", r.start_position_m, 0, 1,
           "[] or [[x, y]]: where it starts (m); given, it is not spaced along the loop, and waypoints_m not given "
           "are the loop's from the next one ahead of it");
  v.optional_number("start_yaw_deg", r.start_yaw_deg, between(-3600.0, 3600.0),
                    "where it faces at the start (deg); null: toward its first waypoint");
  v.points("waypoints_m", r.waypoints_m, 0, 100000,
           "its patrol, in its own order (m); []: the team's loop from the next waypoint ahead of it");
  v.text("avoider", r.avoider, "its avoider; empty: controller.avoider");
  static constexpr std::array<std::string_view, 3> kFto{"same", "on", "off"};
  v.choice("fto", r.fto, kFto, "same: as fto.enabled; on or off: its FTOs whatever fto.enabled says");
  v.points("fto_seed_xy", r.fto_seed_xy, 0, 1,
           "[] or [[x, y]]: its cat-map seed in [0, 1)^2; []: fto.seed_xy moved by its index (the short form's)");
  if (r.waypoints_m.size() == 1) v.fail("waypoints_m", "none, or two or more waypoints", "one waypoint");
  for (const auto& seed : r.fto_seed_xy) {
    if (!(seed.x() >= 0.0 && seed.x() < 1.0 && seed.y() >= 0.0 && seed.y() < 1.0))
      v.fail("fto_seed_xy", "a seed in [0, 1)^2", pair_text(seed));
  }
}

void describe_team(FieldVisitor& v, TeamConfig& t) {
  v.integer("size", t.size, 1, 32,
            "robots in the team, identical, spaced evenly along the mission's loop from robot.start and facing along "
            "it (1: the single-robot run; more: a team, on either engine); robots gives the first ones their own "
            "start, patrol, URDF, avoider and FTOs");
  v.choice("strategy", t.strategy, controllers::kTeamStrategies,
           "cyclic: every robot patrols the whole loop one way, no coordination beyond the start (Chevaleyre 2004); "
           "spacing: cyclic, each robot slowing when it has closed on the robot ahead more than the one behind has "
           "on it; agmon: at every step of Agmon's model every robot goes on with probability agmon_p, or all turn "
           "back together; partition: each robot patrols its own stretch of the loop there and back (Chevaleyre "
           "2004; docs/controllers.md, Teams)");
  v.number("spacing_gain", t.spacing_gain, between(0.0, 100.0),
           "spacing: the slowing per gap imbalance of one spacing (loop length / size)");
  v.number("spacing_min_factor", t.spacing_min_factor, between(0.05, 1.0),
           "spacing: the slowest a robot is asked to go, as a share of the command its avoider gives");
  v.number("spacing_pace", t.spacing_pace, between(0.1, 1.0),
           "spacing: the speed of a robot whose gaps are even, a share of the command its avoider gives; below 1 "
           "the slack lets a robot delayed by a dodge make its time up (docs/controllers.md, Teams)");
  v.integer("agmon_segments", t.agmon_segments, 1, 1000,
            "agmon: d, the model's segments between neighbouring robots; a segment is loop length / (size d), the "
            "model's step the time it takes at agmon_pace times controller.cruise_speed_mps");
  v.number("agmon_pace", t.agmon_pace, between(0.5, 1.0),
           "agmon: the speed the model's grid moves at, a share of controller.cruise_speed_mps; each robot paces "
           "itself to its place on it, and the margin lets a robot that lost time at a corner make it up");
  v.integer("agmon_turn_steps", t.agmon_turn_steps, 1, 500,
            "agmon: tau, how many steps a turn-back holds every robot (turning on the spot, then waiting)");
  v.optional_number("agmon_p", t.agmon_p, NumberRange{0.0, 1.0, true, false},
                    "agmon: the probability of going on at each step (above 0: a team that never goes on never ends "
                    "its laps); null or optimal: the abstract model's optimum p* for d, tau and t = agmon_intruder_s "
                    "in steps, or 1 where no p detects at every segment (t too short for d)",
                    "optimal");
  v.number("agmon_intruder_s", t.agmon_intruder_s, positive(),
           "agmon: the intruder's time T that p* is computed for, when agmon_p is null (s)");
  v.numbers("intruder_s", t.intruder_s, 1, 16, positive(),
            "the intruders' times T (s) of the penetration detection and idleness team.json reports (as protean "
            "perimeter's, from the robots' centres sampled at 10 Hz)");
  v.list_of("robots",
            "the long form: robot k's differences from the short form's robot k, for the first robots (docs/"
            "controllers.md, Teams)",
            t.robots, describe_team_robot, 0, 32);
  if (t.robots.size() > static_cast<std::size_t>(t.size)) {
    v.fail("robots", "at most team.size (" + std::to_string(t.size) + ") entries",
           std::to_string(t.robots.size()) + " entries");
  }
}

void describe_strategy(FieldVisitor& v, StrategyConfig& t) {
  v.text("name", t.name,
         "how the patrol is made unpredictable: fto (the paper's FTOs, the fto section), additional_waypoints, "
         "random_turnback, speed_modulation, heading_jitter, none, or a plugin's (docs/controllers.md, Strategies)");
  v.number("intensity", t.intensity, between(0.0, 10.0),
           "the strategy's one knob: 0 none, 1 its reference strength (fto: the fto section as written; the wait "
           "range t_s is divided by it)");
  v.number("awg_spacing_m", t.awg_spacing_m, positive(),
           "additional_waypoints: one extra waypoint per this much of a side (m)");
  v.number("awg_offset_m", t.awg_offset_m, non_negative(),
           "additional_waypoints: the largest sideways offset lambda at intensity 1 (m)");
  v.number("awg_budget_pct", t.awg_budget_pct, non_negative(),
           "additional_waypoints: a side's altered path is at most this much longer than the side (%)");
  v.number("awg_reach_m", t.awg_reach_m, positive(),
           "additional_waypoints: an extra waypoint is reached inside this radius (m)");
  v.number("turnback_p", t.turnback_p, between(0.0, 1.0),
           "random_turnback: probability of turning back at a waypoint at intensity 1 (at most 1 at any intensity)");
  v.number("speed_depth", t.speed_depth, between(0.0, 0.9),
           "speed_modulation: at intensity 1 each held speed is the cruise speed times a factor in [1 - depth, 1]");
  v.vec2("speed_hold_range_s", t.speed_hold_range_s, positive(), "speed_modulation: how long each speed is held (s)");
  v.number("jitter_angle_deg", t.jitter_angle_deg, between(0.0, 90.0),
           "heading_jitter: heading offset at intensity 1 (deg)");
  v.vec2("jitter_gap_range_s", t.jitter_gap_range_s, positive(), "heading_jitter: wait between offsets (s)");
  v.vec2("jitter_hold_range_s", t.jitter_hold_range_s, positive(), "heading_jitter: how long each offset lasts (s)");
  check_range_pair(v, "speed_hold_range_s", t.speed_hold_range_s);
  check_range_pair(v, "jitter_gap_range_s", t.jitter_gap_range_s);
  check_range_pair(v, "jitter_hold_range_s", t.jitter_hold_range_s);
}

void describe_mission(FieldVisitor& v, MissionConfig& m) {
  v.points("waypoints_m", m.waypoints_m, 1, 100000, "the patrol contour, in order (m)");
  v.boolean("loop", m.loop, "after the last waypoint, head back to the first");
  v.integer("laps", m.laps, 0, 1000000, "laps to complete; 0: run for duration_s");
  v.number("reach_tolerance_m", m.reach_tolerance_m, positive(), "a waypoint is reached inside this radius (m)");
  v.number("stuck_timeout_s", m.stuck_timeout_s, positive(),
           "neither nearer the waypoint nor on new ground this long ends the run as stuck (s)");
}

constexpr std::array<std::pair<CrossSectionAxis, std::string_view>, 2> kAxes{
    {{CrossSectionAxis::x, "x"}, {CrossSectionAxis::y, "y"}}};

void describe_metrics(FieldVisitor& v, MetricsConfig& m) {
  v.vec2("cross_section_point_m", m.cross_section_point_m, any_number(),
         "P on the FTO-free path where the lap spread is measured (m)");
  v.enumeration("cross_section_axis", m.cross_section_axis, kAxes,
                "x: the cross-section is the line x = P.x; y: the line y = P.y");
  v.number("slip_threshold", m.slip_threshold, positive(), "|slip ratio| above this counts as slipping");
  v.number("tracking_window_s", m.tracking_window_s, {0.05, 3600.0, false, false},
           "the commanded (v, omega) is integrated from the real pose over windows this long; the distance "
           "at each window's end is the tracking error (s)");
  v.numbers("lead_times_s", m.lead_times_s, 1, 32, positive(), "adversary prediction horizons (s)");
  v.number("aim_s", m.aim_s, positive(), "sniper's aim time (s)");
  v.number("hit_radius_m", m.hit_radius_m, positive(), "sniper's hit radius (m)");
  v.number("ambush_spacing_m", m.ambush_spacing_m, positive(),
           "the learning ambusher's cross-sections: one every this far along each side of the contour (m)");
  v.number("ambush_corner_margin_m", m.ambush_corner_margin_m, non_negative(),
           "the ambusher's sections start this far after a side's first waypoint and end this far before its next (m)");
  v.number("aware_onset_lag_s", m.aware_onset_lag_s, non_negative(),
           "the method-aware adversary's calibration: how long after an FTO appears the dodge it causes shows in the "
           "trajectory (s; each run reports its own as aware_onset_lag_median_s)");
  v.number("aware_end_lag_s", m.aware_end_lag_s, non_negative(),
           "...and how long after it vanishes the dodge ends (s; aware_end_lag_median_s)");
  v.number("observer_noise_m", m.observer_noise_m, non_negative(),
           "standard deviation of each coordinate the tracking-filter snipers measure (m)");
  v.number("heading_change_threshold_deg", m.heading_change_threshold_deg, {0.0, 180.0, true, false},
           "a heading change above this ends a straight segment (deg)");
  v.boolean("compare_with_fto_free", m.compare_with_fto_free,
            "with FTOs on, also run the scenario without them (into baseline/) for the mission overheads");
}

void describe_output(FieldVisitor& v, OutputConfig& o) {
  v.integer("trajectory_rate_hz", o.trajectory_rate_hz, 1, kMaxRateHz,
            "trajectory.csv rows per simulated second; divides physics.physics_hz");
  v.boolean("render", o.render, "write trajectory.png");
  v.integers("image_size_px", o.image_size_px, 2, 2, 64, 8192, "trajectory.png [width, height] (px)");
  v.integers("laps_shown", o.laps_shown, 0, 10000, 1, 1000000, "laps drawn (1-based); empty: all");
  v.boolean("fto_labels", o.fto_labels, "print each FTO's index beside it");
  v.boolean("slip_overlay", o.slip_overlay, "colour the path by wheel slip ratio");
  v.boolean("frames", o.frames, "write 3D frames/*.png");
  static constexpr std::array<std::string_view, 2> kCameras{"chase", "overview"};
  v.choice("frame_camera", o.frame_camera, kCameras, "chase: behind the robot; overview: the whole workspace");
  v.integer("frame_rate_hz", o.frame_rate_hz, 1, 1000, "frames per simulated second; divides physics.physics_hz");
  v.integers("frame_size_px", o.frame_size_px, 2, 2, 16, 8192, "frame [width, height] (px)");
  v.boolean("video", o.video, "assemble video.mp4 from the frames with ffmpeg");
}

void check_rate_divides(FieldVisitor& v, std::string_view key, std::int64_t rate_hz, std::int64_t physics_hz) {
  if (physics_hz % rate_hz != 0) {
    v.fail(key, "a rate that divides physics.physics_hz (" + std::to_string(physics_hz) + " Hz)",
           std::to_string(rate_hz));
  }
}

}  // namespace

void describe(FieldVisitor& v, Scenario& s) {
  v.integer("version", s.version, 1, 1, "scenario format version");
  v.text("name", s.name, "short name: run folders and plots use it");
  v.text("description", s.description, "free text");
  v.files("plugins", s.plugins,
          "plugin libraries (.so) to load before the run is built: their avoiders, filters and strategies are then "
          "chosen by name (docs/controllers.md, Plugins)");
  v.integer("seed", s.seed, 0, kMaxInt, "master seed: sensor noise and non-chaotic FTO sources");
  v.number("duration_s", s.duration_s, between(0.0, kMaxDurationS),
           "simulated-time cap (s); 0: until the mission's laps are done");
  v.section("workspace", "the rectangle the mission happens in: the robot's footprint never leaves it",
            [&](FieldVisitor& w) { describe_workspace(w, s.workspace); });
  v.section("ground", "ground plane friction", [&](FieldVisitor& w) { describe_ground(w, s.ground); });
  v.list_of("obstacles", "static obstacles", s.obstacles, describe_obstacle, 0, 10000);
  v.section("physics", "the fixed-step physics", [&](FieldVisitor& w) { describe_physics(w, s.physics); });
  v.section("robot", "the robot and how it is driven", [&](FieldVisitor& w) { describe_robot(w, s.robot); });
  v.section("sensor", "the ray-cast range sensor", [&](FieldVisitor& w) { describe_sensor(w, s.sensor); });
  v.section("controller", "the avoider and its limits", [&](FieldVisitor& w) { describe_controller(w, s.controller); });
  v.section("fto", "fictive-temporary obstacles", [&](FieldVisitor& w) { describe_fto(w, s.fto); });
  v.section("strategy", "how the patrol is made unpredictable",
            [&](FieldVisitor& w) { describe_strategy(w, s.strategy); });
  v.section("mission", "the patrol", [&](FieldVisitor& w) { describe_mission(w, s.mission); });
  v.section("team", "several robots on the one patrol (docs/controllers.md, Teams)",
            [&](FieldVisitor& w) { describe_team(w, s.team); });
  v.section("metrics", "what is measured", [&](FieldVisitor& w) { describe_metrics(w, s.metrics); });
  v.section("output", "what a run writes", [&](FieldVisitor& w) { describe_output(w, s.output); });

  // Rules across sections.
  const std::int64_t physics_hz = s.physics.physics_hz;
  check_rate_divides(v, "sensor.rate_hz", s.sensor.rate_hz, physics_hz);
  check_rate_divides(v, "controller.rate_hz", s.controller.rate_hz, physics_hz);
  check_rate_divides(v, "output.trajectory_rate_hz", s.output.trajectory_rate_hz, physics_hz);
  check_rate_divides(v, "output.frame_rate_hz", s.output.frame_rate_hz, physics_hz);
  if (s.fto.appear_distance_m && *s.fto.appear_distance_m > s.sensor.max_range_m) {
    v.fail(
        "fto.appear_distance_m",
        "at most sensor.max_range_m (" + format_number(s.sensor.max_range_m) + " m), or the robot never sees the FTO",
        format_number(*s.fto.appear_distance_m));
  }
  if (!inside(s.workspace, s.robot.start_position_m)) {
    v.fail("robot.start.position_m", workspace_text(s.workspace), pair_text(s.robot.start_position_m));
  }
  for (std::size_t i = 0; i < s.mission.waypoints_m.size(); ++i) {
    if (!inside(s.workspace, s.mission.waypoints_m[i])) {
      v.fail("mission.waypoints_m", workspace_text(s.workspace) + " for every waypoint",
             "waypoint " + std::to_string(i) + " at " + pair_text(s.mission.waypoints_m[i]));
    }
  }
  if (s.mission.laps == 0 && s.duration_s == 0.0) {
    v.fail("mission.laps", "a run that ends: mission.laps > 0 or duration_s > 0", "laps 0 and duration_s 0");
  }
}

}  // namespace protean::sim::scenario
