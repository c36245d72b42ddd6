# Every dependency comes from a Debian 12 package (tools/install_deps.sh installs them)
# and is found the CMake way: a package config or a pkg-config module as an imported target.
find_package(PkgConfig REQUIRED)

# Bullet built with BT_USE_DOUBLE_PRECISION (libbullet-dev ships float and float64).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(Threads REQUIRED)

find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
add_library(protean_stb INTERFACE)
target_include_directories(protean_stb SYSTEM INTERFACE ${STB_INCLUDE_DIR})

if(PROTEAN_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()

# The Python module (tools/python): pybind11 and the interpreter's headers (pybind11-dev,
# python3-dev; numpy is needed at run time only, python3-numpy).
if(PROTEAN_PYTHON)
  # Debian's interpreter, where tools/install_deps.sh puts numpy and pytest (not one a
  # version manager put first on PATH); -DPython3_EXECUTABLE=... chooses another.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG REQUIRED)
endif()
