# ROS1 from Debian's packages. Bags are read and written with rosbag_storage (no ROS master);
# the node additionally needs roscpp. Message headers (sensor_msgs, nav_msgs) are header-only.
# Debian ships rosbag_storage's pluginlib dependency as the ROS2 package, whose headers sit one
# folder deeper (/usr/include/pluginlib/pluginlib/...), so its pkg-config file cannot be used:
# the include folders and libraries are listed here instead.
find_path(LIOSAM_ROSBAG_INCLUDE rosbag/bag.h REQUIRED)
find_path(LIOSAM_SENSOR_MSGS_INCLUDE sensor_msgs/PointCloud2.h REQUIRED)
find_path(LIOSAM_NAV_MSGS_INCLUDE nav_msgs/Odometry.h REQUIRED)
set(LIOSAM_ROS2_SHIM_INCLUDES)
foreach(dir pluginlib class_loader rcutils rcpputils ament_index_cpp)
  if(EXISTS /usr/include/${dir})
    list(APPEND LIOSAM_ROS2_SHIM_INCLUDES /usr/include/${dir})
  endif()
endforeach()
set(LIOSAM_ROSBAG_LIBS)
foreach(lib rosbag_storage roscpp_serialization rostime cpp_common console_bridge roslz4)
  find_library(LIOSAM_LIB_${lib} ${lib} REQUIRED)
  list(APPEND LIOSAM_ROSBAG_LIBS ${LIOSAM_LIB_${lib}})
endforeach()
add_library(liosam_ros1_bag INTERFACE)
target_include_directories(liosam_ros1_bag SYSTEM INTERFACE ${LIOSAM_ROSBAG_INCLUDE}
  ${LIOSAM_SENSOR_MSGS_INCLUDE} ${LIOSAM_NAV_MSGS_INCLUDE} ${LIOSAM_ROS2_SHIM_INCLUDES})
target_link_libraries(liosam_ros1_bag INTERFACE ${LIOSAM_ROSBAG_LIBS})

find_library(LIOSAM_LIB_roscpp roscpp)
set(LIOSAM_HAVE_ROSCPP FALSE)
if(LIOSAM_LIB_roscpp)
  set(LIOSAM_HAVE_ROSCPP TRUE)
endif()
