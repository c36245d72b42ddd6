# protean_text: the error of bad input and numbers as text, beneath every folder that
# reads input (the world's meshes, the robot's URDF, the scenario format).
add_library(protean_text
  text/number_format.cpp
  text/scenario_error.cpp
)
protean_library_includes(protean_text)
protean_target_defaults(protean_text)

# protean_scenario: the scenario format (the only code that reads YAML).
add_library(protean_scenario
  scenario/data_paths.cpp
  scenario/doc_writer.cpp
  scenario/field_visitor.cpp
  scenario/scenario_loader.cpp
  scenario/scenario_schema.cpp
  scenario/sweep_spec.cpp
  scenario/yaml_reader.cpp
  scenario/yaml_writer.cpp
)
protean_library_includes(protean_scenario)
target_link_libraries(protean_scenario PUBLIC protean_text protean_controllers Eigen3::Eigen yaml-cpp PRIVATE ${CMAKE_DL_LIBS})
# The source tree's worlds, used only by code running from this build tree (data_paths.hpp).
target_compile_definitions(protean_scenario PRIVATE PROTEAN_SOURCE_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds"
  PROTEAN_BUILD_DIR="${PROJECT_BINARY_DIR}"
  PROTEAN_INSTALL_WORLDS_DIR="${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/protean/worlds")
protean_target_defaults(protean_scenario)

# protean_sim: the physical world (Bullet, double precision) and the run loop.
add_library(protean_sim
  metrics/adversary.cpp
  metrics/adversary_observer.cpp
  metrics/ambusher.cpp
  metrics/team_ambusher.cpp
  metrics/command_tracker.cpp
  metrics/cross_section.cpp
  metrics/dodge_detector.cpp
  metrics/fto_intervals.cpp
  metrics/filter_sniper.cpp
  metrics/filter_snipers.cpp
  metrics/fto_response.cpp
  metrics/method_aware.cpp
  metrics/run_metrics.cpp
  metrics/slip_statistics.cpp
  metrics/statistics.cpp
  metrics/tracking_filter.cpp
  metrics/twin_divergence.cpp
  metrics/agmon_watch.cpp
  metrics/perimeter_watch.cpp
  metrics/visit_schedule.cpp
  robot/collision_shape.cpp
  robot/diff_drive_robot.cpp
  robot/link_friction.cpp
  robot/mass_properties.cpp
  robot/mesh_uri.cpp
  robot/motor_design.cpp
  robot/robot_description.cpp
  robot/wheel_gains.cpp
  robot/wheel_motor.cpp
  engine/bullet_engine.cpp
  engine/footprint_world.cpp
  engine/kinematic_engine.cpp
  engine/make_engine.cpp
  engine/robot_world.cpp
  run/atomic_file.cpp
  run/folder_lock.cpp
  run/recording_pipeline.cpp
  run/run_folder.cpp
  run/run_result.cpp
  run/run_scenario.cpp
  run/placement_check.cpp
  run/simulation.cpp
  run/agmon_plan.cpp
  run/team_layout.cpp
  run/team_adversaries.cpp
  run/team_metrics.cpp
  run/team_run.cpp
  run/trajectory_columns.cpp
  run/trajectory_recorder.cpp
  run/versions.cpp
  sensor/range_sensor.cpp
  sensor/scan_frame.cpp
  world/contact_friction_solver.cpp
  world/friction_map.cpp
  world/mesh_loader.cpp
  world/obstacle_footprint.cpp
  world/obstacle_shapes.cpp
  world/other_robot_bodies.cpp
  world/physics_world.cpp
  world/workspace_walls.cpp
)
protean_library_includes(protean_sim)
target_link_libraries(protean_sim
  PUBLIC protean_text protean_scenario protean_controllers protean_team PkgConfig::BULLET Threads::Threads
  PRIVATE PkgConfig::URDFDOM tinyobjloader::tinyobjloader_double nlohmann_json::nlohmann_json)
target_compile_definitions(protean_sim PRIVATE PROTEAN_BULLET_VERSION="${BULLET_VERSION}"
  PROTEAN_URDFDOM_VERSION="${URDFDOM_VERSION}" PROTEAN_YAML_CPP_VERSION="${yaml-cpp_VERSION}")
protean_target_defaults(protean_sim)

# protean_bench: the yardsticks `protean bench` measures the pipeline against (the bare
# Bullet loop, the robot in plain Bullet rigid bodies, generated scenery): not part of a run.
add_library(protean_bench
  bench/bare_loop.cpp
  bench/rigid_body_robot.cpp
  bench/scenery.cpp
)
protean_library_includes(protean_bench)
target_link_libraries(protean_bench PUBLIC protean_sim PkgConfig::BULLET)
protean_target_defaults(protean_bench)

