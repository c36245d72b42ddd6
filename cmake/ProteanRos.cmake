# The ROS 1 parts (tools/ros: the module behind protean export and protean ros, the
# protean_fto_filter node): Debian 12's ROS 1 packages (librosbag-dev, libroscpp-dev and
# the message packages; tools/install_deps.sh installs them with the tests), found as the
# catkin packages they are. AUTO builds them when all are there; the program itself never
# links them.
set(PROTEAN_ROS AUTO CACHE STRING "Build the ROS 1 parts: AUTO (when Debian's ROS packages are found), ON or OFF")
set_property(CACHE PROTEAN_ROS PROPERTY STRINGS AUTO ON OFF)
set(PROTEAN_HAVE_ROS OFF)
if(NOT PROTEAN_ROS STREQUAL "OFF")
  # rosbag_storage's CMake files run Python (ament's templates): Debian's interpreter,
  # which holds ament_package, not one a version manager put first on PATH.
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  set(_protean_ros_missing "")
  find_path(PROTEAN_ROSBAG_HEADER rosbag/bag.h)
  if(PROTEAN_ROSBAG_HEADER)
    foreach(_package rosbag_storage roscpp_serialization rostime roscpp)
      find_package(${_package} QUIET)
      if(NOT ${_package}_FOUND)
        list(APPEND _protean_ros_missing ${_package})
      endif()
    endforeach()
  else()
    list(APPEND _protean_ros_missing rosbag_storage)
  endif()
  foreach(_header sensor_msgs/LaserScan.h sensor_msgs/JointState.h nav_msgs/Odometry.h tf2_msgs/TFMessage.h
                  visualization_msgs/MarkerArray.h geometry_msgs/Twist.h std_msgs/String.h)
    string(MAKE_C_IDENTIFIER ${_header} _var)
    find_path(PROTEAN_ROS_${_var} ${_header})
    if(NOT PROTEAN_ROS_${_var})
      list(APPEND _protean_ros_missing ${_header})
    endif()
  endforeach()
  if(_protean_ros_missing STREQUAL "")
    set(PROTEAN_HAVE_ROS ON)
    add_library(protean_ros_deps INTERFACE)
    target_include_directories(protean_ros_deps SYSTEM INTERFACE ${rosbag_storage_INCLUDE_DIRS}
                               ${roscpp_serialization_INCLUDE_DIRS} ${rostime_INCLUDE_DIRS} ${roscpp_INCLUDE_DIRS})
    target_link_libraries(protean_ros_deps INTERFACE ${rosbag_storage_LIBRARIES} ${roscpp_serialization_LIBRARIES}
                          ${rostime_LIBRARIES} ${roscpp_LIBRARIES})
    message(STATUS "protean: ROS 1 found: the ROS module (protean export, protean ros) and protean_fto_filter are built")
  elseif(PROTEAN_ROS STREQUAL "ON")
    message(FATAL_ERROR "PROTEAN_ROS=ON but these ROS 1 parts are missing: ${_protean_ros_missing} "
                        "(bash tools/install_deps.sh installs them)")
  else()
    message(STATUS "protean: ROS 1 not found (${_protean_ros_missing}): built without the ROS module and node")
  endif()
endif()
