# A program of one's own on the installed simulator: find_package(protean) and
# protean::sim, as a user who runs simulations from C++ builds it (tests/install).
cmake_minimum_required(VERSION 3.25)
project(protean_sim_program LANGUAGES CXX)
find_package(protean CONFIG REQUIRED)
if(NOT TARGET protean::sim)
  message(FATAL_ERROR "protean::sim is not defined (missing: ${protean_LIBRARIES_MISSING})")
endif()
add_executable(one_lap main.cpp)
target_link_libraries(one_lap PRIVATE protean::sim)
