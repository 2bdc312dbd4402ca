# The ROS1 node (liosam_node), built when Debian's ROS1 development packages are present:
# roscpp (checked by cmake/Ros1.cmake), tf2_ros, std_srvs and the message headers. Without
# them this folder configures to nothing and the library and CLI build as before.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(LIOSAM_ROSNODE IMPORTED_TARGET roscpp tf2_ros)
endif()
find_path(LIOSAM_STD_SRVS_INCLUDE std_srvs/Trigger.h)
find_path(LIOSAM_STD_MSGS_INCLUDE std_msgs/Float64.h)
find_path(LIOSAM_GEOMETRY_MSGS_INCLUDE geometry_msgs/TransformStamped.h)
find_path(LIOSAM_VISUALIZATION_MSGS_INCLUDE visualization_msgs/MarkerArray.h)
if(NOT LIOSAM_ROSNODE_FOUND OR NOT LIOSAM_STD_SRVS_INCLUDE OR NOT LIOSAM_STD_MSGS_INCLUDE
   OR NOT LIOSAM_GEOMETRY_MSGS_INCLUDE OR NOT LIOSAM_VISUALIZATION_MSGS_INCLUDE)
  message(STATUS "liosam_node not built: needs libroscpp-dev, libtf2-ros-dev, libstd-srvs-dev, "
                 "libstd-msgs-dev, libgeometry-msgs-dev and libvisualization-msgs-dev")
  return()
endif()
message(STATUS "liosam_node: building the ROS1 node")

set(NODE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/liosam/node)

# Everything of the node that can be tested without a ROS master.
add_library(liosam_node_core STATIC
  ${NODE_DIR}/measurement_gate.cpp
  ${NODE_DIR}/input_queue.cpp
  ${NODE_DIR}/gps_message.cpp
  ${NODE_DIR}/loop_markers.cpp
  ${NODE_DIR}/online_estimator.cpp
  ${NODE_DIR}/keyframe_store.cpp
  ${NODE_DIR}/map_clouds.cpp
  ${NODE_DIR}/map_saver.cpp
  ${NODE_DIR}/lag_stats.cpp
  ${NODE_DIR}/xmlrpc_yaml.cpp)
target_include_directories(liosam_node_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_include_directories(liosam_node_core SYSTEM PUBLIC ${LIOSAM_GEOMETRY_MSGS_INCLUDE}
  ${LIOSAM_VISUALIZATION_MSGS_INCLUDE})
target_link_libraries(liosam_node_core PUBLIC liosam PkgConfig::LIOSAM_ROSNODE yaml-cpp)
target_compile_options(liosam_node_core PRIVATE -Wall -Wextra)

add_executable(liosam_node
  ${NODE_DIR}/liosam_node.cpp
  ${NODE_DIR}/node.cpp
  ${NODE_DIR}/map_publisher.cpp
  ${NODE_DIR}/node_params.cpp
  ${NODE_DIR}/ros_messages.cpp)
target_include_directories(liosam_node SYSTEM PRIVATE ${LIOSAM_STD_SRVS_INCLUDE}
  ${LIOSAM_STD_MSGS_INCLUDE} ${LIOSAM_GEOMETRY_MSGS_INCLUDE})
target_link_libraries(liosam_node PRIVATE liosam_node_core spdlog::spdlog fmt::fmt)
target_compile_options(liosam_node PRIVATE -Wall -Wextra)

# The build folder doubles as a ROS package named `liosam` (package.xml, the node, launch/ and
# config/), so that `ROS_PACKAGE_PATH=<build>/ros roslaunch liosam run.launch` finds everything.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/package.xml ${CMAKE_CURRENT_BINARY_DIR}/package.xml COPYONLY)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/launch ${CMAKE_CURRENT_BINARY_DIR}/launch SYMBOLIC)
file(CREATE_LINK ${PROJECT_SOURCE_DIR}/config ${CMAKE_CURRENT_BINARY_DIR}/config SYMBOLIC)

if(LIOSAM_BUILD_TESTS)
  liosam_test(node_core_test
    SOURCES ${NODE_DIR}/measurement_gate_test.cpp ${NODE_DIR}/input_queue_test.cpp ${NODE_DIR}/online_estimator_test.cpp
      ${NODE_DIR}/map_saver_test.cpp ${NODE_DIR}/lag_stats_test.cpp
      ${NODE_DIR}/xmlrpc_yaml_test.cpp ${NODE_DIR}/gps_message_test.cpp ${NODE_DIR}/loop_markers_test.cpp
      ${NODE_DIR}/keyframe_store_test.cpp
    DEPS liosam_node_core liosam_sim)
  # A ROS master, the node and `rosbag play` at 1x and 4x on a simulated campus bag
  # (needs python3-rosbag, python3-rosmaster, python3-rospy and the Python message packages).
  add_test(NAME ros_node COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test/node_test.sh
    $<TARGET_FILE:liosam_node> $<TARGET_FILE:liosam_cli>)
  set_tests_properties(ros_node PROPERTIES TIMEOUT 400)
endif()
