# What `cmake --install build --prefix P` puts where (docs/usage.md, Install):
#   P/bin/protean                          the program (it finds its data relative to itself)
#   P/include/protean/                     the headers: controllers/ (the plugin API and the
#                                          deciding code), sim/ (the simulator), protean/version.hpp
#   P/lib/libprotean_*.a                   the libraries, for programs built on the simulator
#   P/lib/cmake/protean/                   find_package(protean CONFIG): protean::plugin,
#                                          protean::controllers, protean::sim, ...
#   P/lib/pkgconfig/protean.pc             the plugin headers' flags, for builds without CMake
#   P/share/protean/worlds/                the shipped worlds, robots and meshes
#   P/lib/python3/dist-packages/protean/   the Python module (PYTHONPATH=P/lib/python3/dist-packages)
# and `cpack -G DEB` (in the build folder) packages the same tree for /usr.
include(CMakePackageConfigHelpers)

set(PROTEAN_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/protean)

# protean::plugin: what a plugin library builds against. Headers only: the plugin's calls
# into protean (the registry) resolve against the program that loads it.
add_library(protean_plugin INTERFACE)
target_include_directories(protean_plugin INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/protean>)
target_link_libraries(protean_plugin INTERFACE Eigen3::Eigen)
target_compile_features(protean_plugin INTERFACE cxx_std_20)
set_target_properties(protean_plugin PROPERTIES EXPORT_NAME plugin)
add_library(protean::plugin ALIAS protean_plugin)

install(TARGETS protean RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS protean_plugin EXPORT proteanPluginTargets)
install(EXPORT proteanPluginTargets NAMESPACE protean:: DESTINATION ${PROTEAN_CMAKE_DIR})

set(PROTEAN_EXPORTED_LIBRARIES protean_text protean_scenario protean_controllers protean_team protean_sim)
foreach(library ${PROTEAN_EXPORTED_LIBRARIES})
  target_compile_features(${library} PUBLIC cxx_std_20)  # what their headers are written in
  string(REPLACE "protean_" "" short ${library})
  set_target_properties(${library} PROPERTIES EXPORT_NAME ${short})
endforeach()
install(TARGETS ${PROTEAN_EXPORTED_LIBRARIES} EXPORT proteanLibraryTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT proteanLibraryTargets NAMESPACE protean:: DESTINATION ${PROTEAN_CMAKE_DIR})

install(DIRECTORY controllers sim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/protean
  FILES_MATCHING PATTERN "*.hpp" PATTERN "bench" EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/generated/protean/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/protean/protean)
install(DIRECTORY worlds/ DESTINATION ${CMAKE_INSTALL_DATADIR}/protean/worlds)
# The RViz configuration and the Foxglove layout for exported bags (docs/ros.md).
install(DIRECTORY tools/ros/config/ DESTINATION ${CMAKE_INSTALL_DATADIR}/protean/ros COMPONENT ros)

configure_package_config_file(cmake/proteanConfig.cmake.in ${PROJECT_BINARY_DIR}/proteanConfig.cmake
  INSTALL_DESTINATION ${PROTEAN_CMAKE_DIR})
# A plugin holds class layouts of this very version: only the same version fits.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/proteanConfigVersion.cmake COMPATIBILITY ExactVersion)
install(FILES ${PROJECT_BINARY_DIR}/proteanConfig.cmake ${PROJECT_BINARY_DIR}/proteanConfigVersion.cmake
  DESTINATION ${PROTEAN_CMAKE_DIR})
configure_file(cmake/protean.pc.in ${PROJECT_BINARY_DIR}/protean.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/protean.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(PROTEAN_PYTHON)
  # Debian's own place for modules of every python3 (/usr/lib/python3/dist-packages).
  set(PROTEAN_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "where the Python module goes, under the prefix")
  install(TARGETS protean_python LIBRARY DESTINATION ${PROTEAN_PYTHON_INSTALL_DIR}/protean)
  install(DIRECTORY ${PROJECT_BINARY_DIR}/python/protean/ DESTINATION ${PROTEAN_PYTHON_INSTALL_DIR}/protean
    FILES_MATCHING PATTERN "*.py" PATTERN "*.pyi" PATTERN "py.typed" PATTERN "__pycache__" EXCLUDE)
endif()

# The Debian package (cpack -G DEB in the build folder): its dependencies are the packages
# of the libraries the program links (dpkg-shlibdeps), plus what it opens at run time.
set(CPACK_PACKAGE_NAME protean)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_CONTACT "protean developers <protean@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# OSMesa is opened on first use (render/gl_api.cpp), the font read from its Debian path,
# numpy imported by the Python module.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libosmesa6, fonts-dejavu-core")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "python3-numpy, ffmpeg")
# Two packages when the ROS parts are built: protean, and protean-ros (the module behind
# protean export and protean ros, the FTO filter node, the RViz and Foxglove files), so
# that installing protean never brings ROS.
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_PROTEAN_PACKAGE_NAME protean)
set(CPACK_DEBIAN_ROS_PACKAGE_NAME protean-ros)
set(CPACK_DEBIAN_ROS_PACKAGE_DEPENDS "protean (= ${PROJECT_VERSION})")
set(CPACK_COMPONENT_ROS_DESCRIPTION "protean's ROS 1 parts: runs as bags, the FTO filter node, protean ros")
if(PROTEAN_HAVE_ROS)
  set(CPACK_COMPONENTS_ALL protean ros)
else()
  set(CPACK_COMPONENTS_ALL protean)
endif()
include(CPack)
