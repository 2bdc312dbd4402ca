liosam_module(faults
  SOURCES fault_spec.cpp fault.cpp imu_faults.cpp lidar_faults.cpp gps_faults.cpp bag_rewrite.cpp
  DEPS liosam_io)
liosam_test(faults_test
  SOURCES fault_test.cpp
  DEPS liosam_faults)

# End-to-end robustness cases (faults injected into a simulated campus walk, run through
# pipeline::runBag). The recording is simulated once per build directory by the first test
# that needs it (file lock); the setup test removes the previous one so every ctest run uses
# the current simulator.
if(LIOSAM_BUILD_TESTS)
  set(LIOSAM_ROBUSTNESS_DIR ${CMAKE_CURRENT_BINARY_DIR}/robustness_data)
  add_executable(robustness_test
    robustness_fixture.cpp robustness_imu_test.cpp robustness_lidar_test.cpp
    robustness_config_test.cpp robustness_gps_test.cpp)
  target_link_libraries(robustness_test PRIVATE liosam_faults liosam_pipeline liosam_sim
    liosam_eval GTest::gtest GTest::gtest_main)
  target_compile_definitions(robustness_test PRIVATE
    LIOSAM_ROBUSTNESS_DIR="${LIOSAM_ROBUSTNESS_DIR}")
  add_test(NAME robustness_fresh_data
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${LIOSAM_ROBUSTNESS_DIR})
  set_tests_properties(robustness_fresh_data PROPERTIES FIXTURES_SETUP robustness_data
    LABELS robustness)
  gtest_discover_tests(robustness_test DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 300 LABELS robustness FIXTURES_REQUIRED robustness_data)
endif()
liosam_test(gps_faults_test
  SOURCES gps_faults_test.cpp
  DEPS liosam_faults liosam_graph)
# Standing still, open field, moving start: the odometry on scenarios simulated in memory
# (odometry/sim_run.cpp, the odometry tests' support); see each test for its cost.
liosam_test(robustness_geometry_test
  SOURCES robustness_geometry_test.cpp ${PROJECT_SOURCE_DIR}/src/liosam/odometry/sim_run.cpp
  DEPS liosam_odometry liosam_sim
  TIMEOUT 300)
