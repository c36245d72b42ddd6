add_executable(protean
  protean/agmon_command.cpp
  protean/bench_command.cpp
  protean/bench_scaling_world.cpp
  protean/bench_team.cpp
  protean/check_command.cpp
  protean/child_process.cpp
  protean/claimed_keys.cpp
  protean/command_line.cpp
  protean/compare_command.cpp
  protean/ros_commands_loader.cpp
  protean/export_command.cpp
  protean/ros_command.cpp
  protean/job_pool.cpp
  protean/main.cpp
  protean/merge_command.cpp
  protean/output_lock.cpp
  protean/perimeter_command.cpp
  protean/plugin_options.cpp
  protean/progress_bar.cpp
  protean/report_text.cpp
  protean/render_command.cpp
  protean/run_command.cpp
  protean/schema_command.cpp
  protean/sensitivity_command.cpp
  protean/strategies_command.cpp
  protean/strategy_study.cpp
  protean/study_sweep.cpp
  protean/sweep_command.cpp
  protean/sweep_plot.cpp
  protean/sweep_table.cpp
  protean/table1_command.cpp
  protean/team_command.cpp
  protean/team_study.cpp
  protean/threat_command.cpp
  protean/worker_command.cpp
)
target_include_directories(protean PRIVATE ${PROJECT_SOURCE_DIR})
# The commit, for --version: written at every build, rewritten only when it changed.
set(PROTEAN_COMMIT_SOURCE ${PROJECT_BINARY_DIR}/generated/build_commit.cpp)
add_custom_target(protean_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${PROTEAN_COMMIT_SOURCE}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${PROTEAN_COMMIT_SOURCE}
  COMMENT "protean's commit for --version")
target_sources(protean PRIVATE ${PROTEAN_COMMIT_SOURCE})
set_source_files_properties(${PROTEAN_COMMIT_SOURCE} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_dependencies(protean protean_build_commit)
# The commands are glue (options, files, tables) around the libraries, which keep their
# optimisation: -O1 halves the time CLI11's header-only code takes to compile in each.
target_compile_options(protean PRIVATE -O1)
target_link_libraries(protean PRIVATE protean_team protean_sim protean_bench protean_render CLI11::CLI11 nlohmann_json::nlohmann_json)
protean_target_defaults(protean)
# Plugins loaded with --plugin resolve the registry's symbols against the executable.
set_target_properties(protean PROPERTIES ENABLE_EXPORTS ON)

# protean export and protean ros load their ROS code from a module
# (tools/protean/ros_commands_api.hpp): the program links no ROS library.
target_compile_definitions(protean PRIVATE
  PROTEAN_ROS_MODULE_INSTALL_REL="${CMAKE_INSTALL_LIBDIR}/protean/libprotean_ros_commands.so")
if(PROTEAN_HAVE_ROS)
  set(PROTEAN_ROS_SOURCES ros/run_capture.cpp ros/ros_messages.cpp ros/world_markers.cpp ros/bag_export.cpp)
  # The module: protean's headers only, its calls into protean resolved against the
  # program (ENABLE_EXPORTS), as a plugin's are; it must hold no second copy of them.
  add_library(protean_ros_commands MODULE ros/commands_module.cpp ros/export_run.cpp ros/drive_run.cpp
    ros/ros_drive_link.cpp ${PROTEAN_ROS_SOURCES})
  target_link_libraries(protean_ros_commands PRIVATE protean_plugin nlohmann_json::nlohmann_json protean_ros_deps
    PkgConfig::URDFDOM)
  target_include_directories(protean_ros_commands PRIVATE ${PROJECT_SOURCE_DIR})
  protean_target_defaults(protean_ros_commands)
  install(TARGETS protean_ros_commands LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/protean COMPONENT ros)

  # The paper's FTOs as a ROS node between a laser driver and a planner (docs/ros.md), a
  # program of its own. It lives in a ROS package folder (package.xml, launch/), which
  # roslaunch finds on ROS_PACKAGE_PATH: build/ros here, lib/protean/ros installed.
  set(PROTEAN_ROS_PACKAGE_DIR ${PROJECT_BINARY_DIR}/ros/protean)
  add_executable(protean_fto_filter ros/fto_filter_node.cpp ros/scan_fto_filter.cpp ros/ros_messages.cpp)
  target_link_libraries(protean_fto_filter PRIVATE protean_sim protean_ros_deps)
  target_include_directories(protean_fto_filter PRIVATE ${PROJECT_SOURCE_DIR})
  protean_target_defaults(protean_fto_filter)
  set_target_properties(protean_fto_filter PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROTEAN_ROS_PACKAGE_DIR})
  configure_file(ros/package.xml.in ${PROTEAN_ROS_PACKAGE_DIR}/package.xml @ONLY)
  configure_file(ros/launch/fto_filter.launch ${PROTEAN_ROS_PACKAGE_DIR}/launch/fto_filter.launch COPYONLY)
  set(PROTEAN_ROS_PACKAGE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/protean/ros/protean)
  install(TARGETS protean_fto_filter RUNTIME DESTINATION ${PROTEAN_ROS_PACKAGE_INSTALL_DIR} COMPONENT ros)
  install(FILES ${PROTEAN_ROS_PACKAGE_DIR}/package.xml DESTINATION ${PROTEAN_ROS_PACKAGE_INSTALL_DIR} COMPONENT ros)
  install(FILES ros/launch/fto_filter.launch DESTINATION ${PROTEAN_ROS_PACKAGE_INSTALL_DIR}/launch COMPONENT ros)
endif()

if(PROTEAN_PYTHON)
  add_subdirectory(python)
endif()
