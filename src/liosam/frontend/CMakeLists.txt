liosam_module(frontend
  SOURCES
    beam_table.cpp
    deskew.cpp
    feature_extraction.cpp
    front_end.cpp
    neighbourhood_features.cpp
    projection.cpp
    ring_time_inference.cpp
    smoothness.cpp
    voxel_downsample.cpp
  DEPS liosam_core nanoflann::nanoflann TBB::tbb)

liosam_test(frontend_test
  SOURCES
    beam_table_test.cpp
    deskew_test.cpp
    feature_extraction_test.cpp
    front_end_test.cpp
    neighbourhood_features_test.cpp
    projection_test.cpp
    ring_time_inference_test.cpp
    smoothness_test.cpp
    test_scene.cpp
    voxel_downsample_test.cpp
  DEPS liosam_frontend)

# On simulated scans; the simulated IMU is integrated with the IMU layer's propagation.
liosam_test(frontend_sim_test
  SOURCES front_end_sim_test.cpp feature_quality_sim_test.cpp sim_feature_truth.cpp
  DEPS liosam_frontend liosam_sim liosam_imu)

liosam_benchmark(frontend_benchmark
  SOURCES frontend_benchmark.cpp test_scene.cpp
  DEPS liosam_frontend liosam_sim)
