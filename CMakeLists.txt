cmake_minimum_required(VERSION 3.25)
project(protean VERSION 0.1.0 DESCRIPTION "Protean patrol robot simulator" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(PROTEAN_BUILD_TESTS "Build the Catch2 test suite" ${PROJECT_IS_TOP_LEVEL})
option(PROTEAN_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(PROTEAN_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PROTEAN_SANITIZER_TEST "Register the test that builds and runs the fast tests under the sanitizers" ON)
option(PROTEAN_FUZZ "Build the libFuzzer targets (clang): instruments everything for fuzzing" OFF)
option(PROTEAN_PYTHON "Build the Python module into build/python (pybind11)" ON)

# Same scenario and seed on the same build must give bit-identical output: no FMA
# contraction, no fast-math.
add_compile_options(-ffp-contract=off)

if(PROTEAN_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(PROTEAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/ProteanDependencies.cmake)
include(cmake/ProteanRos.cmake)
include(GNUInstallDirs)

# The one version number is project(VERSION) above: generated/protean/version.hpp carries
# it to the code (and to plugins, which record the version they were built against).
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/protean/version.hpp @ONLY)

# The libraries' headers: the source tree while building, include/protean once installed.
function(protean_library_includes target)
  target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/protean>)
endfunction()

function(protean_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Wno-restrict)
  if(PROTEAN_WARNINGS_AS_ERRORS)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# What cmake --install and the Debian packages hold: the ROS parts are a component of
# their own (protean-ros), everything else is protean's.
set(CMAKE_INSTALL_DEFAULT_COMPONENT_NAME protean)
add_subdirectory(controllers)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(tools)

include(cmake/ProteanInstall.cmake)

if(PROTEAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(PROTEAN_FUZZ)
  add_executable(protean_scenario_fuzzer tests/fuzz/scenario_fuzzer.cpp)
  target_link_libraries(protean_scenario_fuzzer PRIVATE protean_scenario)
  target_link_options(protean_scenario_fuzzer PRIVATE -fsanitize=fuzzer)
  add_executable(protean_crashing_fuzzer tests/fuzz/crashing_fuzzer.cpp)
  target_link_options(protean_crashing_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
