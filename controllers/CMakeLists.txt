# protean_controllers: everything that decides. Pure code on Eigen: no Bullet here.
add_library(protean_controllers
  avoiders/go_to_goal.cpp
  core/diff_drive_kinematics.cpp
  core/types.cpp
  geometry/polygon.cpp
  mission/patrol_mission.cpp
)
target_include_directories(protean_controllers PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(protean_controllers PUBLIC Eigen3::Eigen)
protean_target_defaults(protean_controllers)
