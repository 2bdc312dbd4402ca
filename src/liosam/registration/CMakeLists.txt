liosam_module(registration
  SOURCES
    correspondence.cpp
    neighbor_cache.cpp
    degeneracy.cpp
    local_map.cpp
    sub_keyframes.cpp
    scan_match_factor.cpp
    scan_matcher.cpp
    voxel_downsample.cpp
    voxel_map.cpp
    voxel_map_knn.cpp
  DEPS liosam_core Ceres::ceres TBB::tbb Eigen3::Eigen)

liosam_test(registration_test
  SOURCES
    test_scene.cpp
    correspondence_test.cpp
    scan_match_factor_test.cpp
    scan_matcher_test.cpp
    sub_keyframes_test.cpp
    voxel_downsample_test.cpp
    voxel_map_test.cpp
  DEPS liosam_registration)

liosam_benchmark(registration_benchmark
  SOURCES test_scene.cpp registration_benchmark.cpp
  DEPS liosam_registration nanoflann::nanoflann)

# Registration bias against a map at the true poses, on a simulated scenario (see the file).
liosam_benchmark(registration_bias_benchmark
  SOURCES registration_bias_benchmark.cpp bias_benchmark_support.cpp ../frontend/sim_feature_truth.cpp
  DEPS liosam_registration liosam_frontend liosam_imu liosam_sim CLI11::CLI11)
