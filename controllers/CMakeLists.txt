# protean_controllers: everything that decides. Pure code on Eigen: no Bullet here.
add_library(protean_controllers
  avoiders/boundary_follower.cpp
  avoiders/bug.cpp
  avoiders/go_to_goal.cpp
  avoiders/loop_detector.cpp
  avoiders/scan_geometry.cpp
  avoiders/speed_guard.cpp
  avoiders/tangent_bug.cpp
  core/diff_drive_kinematics.cpp
  plugins/plugin_registry.cpp
  core/types.cpp
  fto/fto_injector.cpp
  fto/fto_schedule.cpp
  fto/fto_source.cpp
  fto/keyed_source.cpp
  fto/sensed_obstacles.cpp
  geometry/arc.cpp
  geometry/closed_loop.cpp
  geometry/grid_cells.cpp
  geometry/polygon.cpp
  geometry/ray_cast.cpp
  mission/patrol_mission.cpp
  mission/workspace.cpp
  mission/workspace_fence.cpp
  strategy/additional_waypoints.cpp
  strategy/fto_strategy.cpp
  strategy/heading_jitter.cpp
  strategy/random_turnback.cpp
  strategy/speed_modulation.cpp
)
protean_library_includes(protean_controllers)
target_link_libraries(protean_controllers PUBLIC Eigen3::Eigen PRIVATE ${CMAKE_DL_LIBS} PkgConfig::SODIUM)
protean_target_defaults(protean_controllers)

# protean_team: the team's decisions and plain math, with their own tests: Agmon's abstract
# perimeter-patrol model (the anchor the physical teams are measured against), the headway
# rule and the following guard.
add_library(protean_team team/agmon_clock.cpp team/agmon_model.cpp team/following_guard.cpp team/grid_pace.cpp team/headway.cpp)
protean_library_includes(protean_team)
target_link_libraries(protean_team PUBLIC protean_controllers)
protean_target_defaults(protean_team)
