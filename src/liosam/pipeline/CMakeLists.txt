liosam_module(pipeline
  SOURCES corrected_trajectory.cpp extrinsic_check.cpp extrinsic_residuals.cpp ground_plane.cpp lio_sam_system.cpp offline_run.cpp run_outputs.cpp run_summary.cpp
          world_map.cpp
  DEPS liosam_io liosam_output liosam_odometry liosam_graph nlohmann_json::nlohmann_json spdlog::spdlog)

# The whole library under one name, for programs built on liosam.
add_library(liosam INTERFACE)
target_link_libraries(liosam INTERFACE liosam_pipeline)

# The extrinsic check's parts on synthetic clouds and rotations, the run summary, the saved
# map's voxel merge (< 1 s).
liosam_test(pipeline_parts_test
  SOURCES extrinsic_check_test.cpp run_summary_test.cpp world_map_test.cpp
  DEPS liosam_pipeline)

liosam_test(pipeline_test
  SOURCES offline_run_test.cpp
  DEPS liosam_pipeline liosam_sim liosam_eval
  TIMEOUT 600)

# The same bag twice, the second time with every core loaded by busy processes: identical files.
liosam_test(determinism_under_load_test
  SOURCES determinism_under_load_test.cpp
  DEPS liosam_pipeline liosam_sim
  TIMEOUT 600)

# LIO-GPS against LIO-odom on a 30 s simulated drive.
liosam_test(gps_run_test
  SOURCES gps_run_test.cpp
  DEPS liosam_pipeline liosam_sim liosam_eval
  TIMEOUT 300)

# Building map_cloud.pcd from a run's keyframe clouds (world_map_benchmark --run DIR).
liosam_benchmark(world_map_benchmark
  SOURCES world_map_benchmark.cpp
  DEPS liosam_pipeline)
