include(Catch)

add_library(protean_test_main OBJECT support/test_main.cpp)
target_link_libraries(protean_test_main PUBLIC Catch2::Catch2)
# The test code drives the libraries, which keep their optimisation: -O1 is enough for it
# (-O0 in the sanitizers' tree) and compiles in a fraction of the time. Catch2's own main
# (the slowest file of the suite to compile) is built at -O0 and is none of our code to
# sanitize.
set(PROTEAN_TEST_CODE_OPTIONS $<IF:$<BOOL:${PROTEAN_SANITIZE}>,-O0,-O1>)
target_compile_options(protean_test_main PRIVATE -O0 $<$<BOOL:${PROTEAN_SANITIZE}>:-fno-sanitize=all>)

# One test binary per library, tests mirroring the source tree.
function(protean_add_test_binary name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE protean_test_main Catch2::Catch2)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    PROTEAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PROTEAN_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_compile_options(${name} PRIVATE ${PROTEAN_TEST_CODE_OPTIONS})
  # Catch2's single header, parsed once per binary instead of once per test file.
  target_precompile_headers(${name} PRIVATE <catch2/catch.hpp>)
  protean_target_defaults(${name})
endfunction()

protean_add_test_binary(protean_scenario_tests
  scenario/number_format_test.cpp
  scenario/scenario_loader_test.cpp
  scenario/malformed_corpus_test.cpp
  scenario/sweep_spec_test.cpp
)
target_link_libraries(protean_scenario_tests PRIVATE protean_scenario)
# --warn NoTests: a ctest entry whose name no longer finds its case (CMake splits a name at
# ';', so such a case would run nothing) fails rather than passes.
catch_discover_tests(protean_scenario_tests TEST_PREFIX "scenario: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS "unit")

protean_add_test_binary(protean_controllers_tests
  controllers/agmon_clock_test.cpp
  controllers/agmon_model_test.cpp
  controllers/closed_loop_test.cpp
  controllers/following_guard_test.cpp
  controllers/headway_test.cpp
  controllers/arc_test.cpp
  controllers/boundary_follower_test.cpp
  controllers/diff_drive_kinematics_test.cpp
  controllers/fto_injector_test.cpp
  controllers/fto_schedule_test.cpp
  controllers/fto_source_test.cpp
  controllers/keyed_source_test.cpp
  controllers/loop_detector_test.cpp
  controllers/patrol_mission_test.cpp
  controllers/plugin_loading_test.cpp
  controllers/polygon_test.cpp
  controllers/scan_geometry_test.cpp
  controllers/speed_guard_test.cpp
  controllers/strategy_test.cpp
  controllers/tangent_bug_test.cpp
  controllers/workspace_test.cpp
)
target_link_libraries(protean_controllers_tests PRIVATE protean_controllers protean_team)
catch_discover_tests(protean_controllers_tests TEST_PREFIX "controllers: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS "unit")

protean_add_test_binary(protean_sim_tests
  sim/diff_drive_robot_test.cpp
  sim/kinematic_engine_test.cpp
  sim/bullet_golden_test.cpp
  sim/contact_rules_test.cpp
  sim/metrics_test.cpp
  sim/mesh_loader_test.cpp
  sim/range_sensor_test.cpp
  sim/recording_pipeline_test.cpp
  sim/rigid_body_robot_test.cpp
  sim/slip_test.cpp
  sim/tracking_filter_test.cpp
  sim/gain_schedule_test.cpp
  sim/ambusher_test.cpp
  sim/team_ambusher_test.cpp
  sim/agmon_watch_test.cpp
  sim/perimeter_watch_test.cpp
  sim/team_adversaries_test.cpp
  sim/team_run_test.cpp
  sim/visit_schedule_test.cpp
  sim/method_aware_test.cpp
  sim/twin_divergence_test.cpp
  sim/robot_description_test.cpp
  sim/scenery_test.cpp
  sim/shipped_robots_test.cpp
  sim/wheel_motor_test.cpp
  sim/workspace_walls_test.cpp
  support/run_process.cpp
)
target_link_libraries(protean_sim_tests PRIVATE protean_sim protean_bench)
target_compile_definitions(protean_sim_tests PRIVATE PROTEAN_EXE="$<TARGET_FILE:protean>")
catch_discover_tests(protean_sim_tests TEST_PREFIX "sim: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS "physics")
# Hidden ([.slow]) Catch2 cases are not discovered: register them as one labelled test.
add_test(NAME "sim: slow physics" COMMAND protean_sim_tests "[slow]")
set_tests_properties("sim: slow physics" PROPERTIES LABELS "slow")

protean_add_test_binary(protean_scenario_run_tests
  scenarios/avoidance_test.cpp
  scenarios/trap_worlds_test.cpp
  scenarios/shipped_robots_lap_test.cpp
  scenarios/zigzag_test.cpp
  scenarios/table1_expectations_test.cpp
  scenarios/strategies_test.cpp
  support/run_process.cpp
)
target_link_libraries(protean_scenario_run_tests PRIVATE protean_sim)
target_compile_definitions(protean_scenario_run_tests PRIVATE PROTEAN_EXE="$<TARGET_FILE:protean>")
catch_discover_tests(protean_scenario_run_tests TEST_PREFIX "scenarios: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS "scenario")

add_test(NAME "scenarios: random trap worlds reached or found unreachable"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/random_traps_test.sh $<TARGET_FILE:protean> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/random_traps)
set_tests_properties("scenarios: random trap worlds reached or found unreachable" PROPERTIES LABELS "scenario" TIMEOUT 600)

# Generated patrol worlds (tools/traps/patrol_worlds.py), each in all eight Table-1
# timings: every one feasible without FTOs must complete every FTO run, no collision. The
# first six worlds of the 200-world study (seed 1000; docs/controllers.md, "Worlds it was
# not tuned on", which also lists the study's misses): a guard that they stay kept.
add_test(NAME "scenarios: generated patrol worlds keep their mission with FTOs on"
  COMMAND bash ${PROJECT_SOURCE_DIR}/tools/traps/patrol_check.sh 6 1000 ${CMAKE_CURRENT_BINARY_DIR}/patrol_worlds $<TARGET_FILE:protean>)
set_tests_properties("scenarios: generated patrol worlds keep their mission with FTOs on" PROPERTIES LABELS "scenario" TIMEOUT 600)

# The results pages and docs images are written by tools/reproduce_docs.sh; its reduced
# set (--quick) must write every one of them from this build, and the docs may hold no
# page or image it does not write.
add_test(NAME "docs: tools/reproduce_docs.sh --quick writes every results page and image"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/reproduce_docs_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/docs_quick)
set_tests_properties("docs: tools/reproduce_docs.sh --quick writes every results page and image" PROPERTIES
  LABELS "docs;slow" TIMEOUT 900)

add_test(NAME "style: the code follows .clang-format"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/style/clang_format_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties("style: the code follows .clang-format" PROPERTIES LABELS "unit" SKIP_RETURN_CODE 77)

add_test(NAME "install: cmake --install, then the program, a plugin and Python with the clone hidden"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties("install: cmake --install, then the program, a plugin and Python with the clone hidden"
  PROPERTIES LABELS "install;slow" TIMEOUT 900)

# A plugin built the way a user builds one: headers only, symbols from the executable.
add_library(protean_test_circle_plugin MODULE plugins/circle_avoider.cpp)
target_link_libraries(protean_test_circle_plugin PRIVATE protean::plugin)
add_library(protean_test_blind_plugin MODULE plugins/blind_sector_filter.cpp)
target_link_libraries(protean_test_blind_plugin PRIVATE protean::plugin)
# Libraries protean must refuse, each with its reason.
foreach(bad wrong_version throwing no_symbol)
  add_library(protean_test_${bad}_plugin MODULE plugins/${bad}_plugin.cpp)
  target_link_libraries(protean_test_${bad}_plugin PRIVATE protean::plugin)
endforeach()
# The controllers' tests load them in process: the binary exports the registry as the
# program does.
set_target_properties(protean_controllers_tests PROPERTIES ENABLE_EXPORTS ON)
# The test plugins' paths, for every test binary that loads them.
set(PROTEAN_TEST_PLUGIN_PATHS PROTEAN_TEST_PLUGIN="$<TARGET_FILE:protean_test_circle_plugin>"
  PROTEAN_TEST_FILTER_PLUGIN="$<TARGET_FILE:protean_test_blind_plugin>"
  PROTEAN_TEST_WRONG_VERSION_PLUGIN="$<TARGET_FILE:protean_test_wrong_version_plugin>"
  PROTEAN_TEST_THROWING_PLUGIN="$<TARGET_FILE:protean_test_throwing_plugin>"
  PROTEAN_TEST_NO_SYMBOL_PLUGIN="$<TARGET_FILE:protean_test_no_symbol_plugin>")
set(PROTEAN_TEST_PLUGINS protean_test_circle_plugin protean_test_blind_plugin protean_test_wrong_version_plugin
  protean_test_throwing_plugin protean_test_no_symbol_plugin)
target_compile_definitions(protean_controllers_tests PRIVATE ${PROTEAN_TEST_PLUGIN_PATHS})
add_dependencies(protean_controllers_tests ${PROTEAN_TEST_PLUGINS})

protean_add_test_binary(protean_render_tests
  render/canvas_2d_test.cpp
  render/scene_renderer_test.cpp
  render/trajectory_plot_test.cpp
)
target_link_libraries(protean_render_tests PRIVATE protean_render)
catch_discover_tests(protean_render_tests TEST_PREFIX "render: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS "render")

protean_add_test_binary(protean_cli_tests
  tools/agmon_cli_test.cpp
  tools/perimeter_cli_test.cpp
  tools/cli_check_test.cpp
  tools/cli_compare_test.cpp
  tools/cli_folders_test.cpp
  tools/cli_render_test.cpp
  tools/cli_run_test.cpp
  tools/cli_soak_test.cpp
  tools/cli_sweep_test.cpp
  tools/cli_table1_test.cpp
  tools/sensitivity_cli_test.cpp
  tools/threat_cli_test.cpp
  tools/strategies_cli_test.cpp
  tools/team_cli_test.cpp
  ${PROJECT_SOURCE_DIR}/tools/protean/strategy_study.cpp
  ${PROJECT_SOURCE_DIR}/tools/protean/team_study.cpp
  ${PROJECT_SOURCE_DIR}/tools/protean/report_text.cpp
  support/run_process.cpp
)
target_link_libraries(protean_cli_tests PRIVATE protean_render nlohmann_json::nlohmann_json)
target_compile_definitions(protean_cli_tests PRIVATE PROTEAN_EXE="$<TARGET_FILE:protean>" ${PROTEAN_TEST_PLUGIN_PATHS})
add_dependencies(protean_cli_tests protean ${PROTEAN_TEST_PLUGINS})
catch_discover_tests(protean_cli_tests TEST_PREFIX "cli: " EXTRA_ARGS --warn NoTests PROPERTIES LABELS "cli")
add_test(NAME "cli: soak, 200 laps twice" COMMAND protean_cli_tests "[soak]")
set_tests_properties("cli: soak, 200 laps twice" PROPERTIES LABELS "soak" TIMEOUT 1200)

# The cluster path: a single-node Slurm on this machine runs a sweep as a job array.
add_test(NAME "slurm: a sweep as a job array equals the local sweep"
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/sweep_on_slurm_test.sh $<TARGET_FILE:protean> ${PROJECT_SOURCE_DIR})
set_tests_properties("slurm: a sweep as a job array equals the local sweep" PROPERTIES
  LABELS "slurm" TIMEOUT 300 SKIP_RETURN_CODE 77 ENVIRONMENT "PROTEAN_CI=$ENV{PROTEAN_CI}")

# Sanitizers and fuzzing: each builds its own tree (inside this build folder) and runs it.
if(PROTEAN_SANITIZER_TEST)
  add_test(NAME "sanitize: fast tests under AddressSanitizer and UBSan"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sanitize/run_sanitized_tests.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/sanitize)
  # The longest test (it builds a tree of its own) starts first, so that the rest of the
  # suite runs beside it instead of after it.
  set_tests_properties("sanitize: fast tests under AddressSanitizer and UBSan" PROPERTIES LABELS "sanitize" TIMEOUT 1500
    COST 10000)
  add_test(NAME "fuzz: the scenario loader and --set parser for 60 s"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz 60)
  set_tests_properties("fuzz: the scenario loader and --set parser for 60 s" PROPERTIES
    LABELS "fuzz" TIMEOUT 900 SKIP_RETURN_CODE 77 RESOURCE_LOCK fuzz_build ENVIRONMENT "PROTEAN_CI=$ENV{PROTEAN_CI}")
  # No skip code here: a runner that turned this finding into a skip would fail.
  add_test(NAME "fuzz: a finding fails its test and the reproducer is kept"
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/finding_fails_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz)
  set_tests_properties("fuzz: a finding fails its test and the reproducer is kept" PROPERTIES
    LABELS "fuzz" TIMEOUT 900 RESOURCE_LOCK fuzz_build ENVIRONMENT "PROTEAN_CI=$ENV{PROTEAN_CI}")
endif()

# The Python module, through pytest with the interpreter it was built for.
if(PROTEAN_PYTHON)
  add_test(NAME "python: the protean module (pytest)"
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties("python: the protean module (pytest)" PROPERTIES
    LABELS "python" TIMEOUT 600 ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PROTEAN_BUILD_DIR=${CMAKE_BINARY_DIR}")
endif()

# The ROS 1 parts through Debian's rospy, rosbag, rosmaster and roslaunch (Debian's
# interpreter holds them, whichever Python the module was built for).
if(PROTEAN_HAVE_ROS)
  add_test(NAME "ros: bags read back with rosbag, the FTO filter node and protean ros with a rosmaster (pytest)"
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/ros)
  set_tests_properties("ros: bags read back with rosbag, the FTO filter node and protean ros with a rosmaster (pytest)" PROPERTIES
    LABELS "ros" TIMEOUT 600
    ENVIRONMENT "PROTEAN_EXE=$<TARGET_FILE:protean>;ROS_PACKAGE_PATH=${CMAKE_BINARY_DIR}/ros")
endif()
