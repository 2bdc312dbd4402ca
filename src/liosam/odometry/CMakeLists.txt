liosam_module(odometry
  SOURCES lidar_pose_factor.cpp marginal_prior.cpp sliding_window.cpp lidar_inertial_odometry.cpp
    imu_gap_bridge.cpp
  DEPS liosam_imu liosam_frontend liosam_registration Ceres::ceres spdlog::spdlog TBB::tbb)
liosam_test(odometry_test
  SOURCES factors_test.cpp sliding_window_test.cpp
  DEPS liosam_odometry)
# On scenarios simulated in memory; see each test for its cost.
liosam_test(odometry_sim_test
  SOURCES sim_run.cpp odometry_sim_test.cpp
  DEPS liosam_odometry liosam_sim)
liosam_benchmark(odometry_benchmark
  SOURCES sliding_window_benchmark.cpp
  DEPS liosam_odometry)
