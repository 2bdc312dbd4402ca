liosam_module(imu
  SOURCES
    bias_factor.cpp
    imu_factor.cpp
    imu_noise.cpp
    imu_signal.cpp
    pose_manifold.cpp
    preintegration.cpp
    prior_factors.cpp
  DEPS liosam_core Ceres::ceres spdlog::spdlog fmt::fmt)
liosam_test(imu_test
  SOURCES
    imu_factor_test.cpp
    preintegration_test.cpp
  DEPS liosam_imu)
