liosam_module(registration
  SOURCES
    correspondence.cpp
    degeneracy.cpp
    local_map.cpp
    scan_match_factor.cpp
    scan_matcher.cpp
    voxel_downsample.cpp
    voxel_map.cpp
  DEPS liosam_core Ceres::ceres TBB::tbb Eigen3::Eigen)

liosam_test(registration_test
  SOURCES
    test_scene.cpp
    scan_match_factor_test.cpp
    scan_matcher_test.cpp
    voxel_downsample_test.cpp
    voxel_map_test.cpp
  DEPS liosam_registration)
