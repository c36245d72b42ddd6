# protean_scenario: the scenario format (the only code that reads YAML).
add_library(protean_scenario
  scenario/doc_writer.cpp
  scenario/field_visitor.cpp
  scenario/number_format.cpp
  scenario/scenario_error.cpp
  scenario/scenario_loader.cpp
  scenario/scenario_schema.cpp
  scenario/yaml_reader.cpp
  scenario/yaml_writer.cpp
)
target_include_directories(protean_scenario PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(protean_scenario PUBLIC protean_controllers Eigen3::Eigen yaml-cpp)
target_compile_definitions(protean_scenario PRIVATE PROTEAN_WORLDS_DIR="${PROTEAN_WORLDS_DIR}")
protean_target_defaults(protean_scenario)

# protean_sim: the physical world and the run loop.
add_library(protean_sim
  run/atomic_file.cpp
  run/run_folder.cpp
  run/run_result.cpp
  run/run_scenario.cpp
  run/versions.cpp
)
target_include_directories(protean_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(protean_sim PUBLIC protean_scenario protean_controllers nlohmann_json::nlohmann_json)
protean_target_defaults(protean_sim)
target_compile_definitions(protean_sim PRIVATE PROTEAN_VERSION="${PROJECT_VERSION}")
