liosam_module(imu
  SOURCES
    bias_factor.cpp
    gravity_tilt.cpp
    imu_buffer.cpp
    imu_factor.cpp
    imu_noise.cpp
    imu_odometry.cpp
    imu_signal.cpp
    initialization.cpp
    pose_manifold.cpp
    preintegration.cpp
    prior_factors.cpp
    propagation.cpp
  DEPS liosam_core Ceres::ceres spdlog::spdlog fmt::fmt)
liosam_test(imu_test
  SOURCES
    covariance_test.cpp
    imu_buffer_test.cpp
    imu_factor_test.cpp
    imu_noise_test.cpp
    initialization_test.cpp
    preintegration_test.cpp
    propagation_test.cpp
  DEPS liosam_imu)
liosam_benchmark(imu_benchmark
  SOURCES imu_benchmark.cpp
  DEPS liosam_imu)
