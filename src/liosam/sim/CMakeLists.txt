liosam_module(sim
  SOURCES
    terrain.cpp primitives.cpp world.cpp world_builder.cpp signal.cpp path.cpp
    trajectory_model.cpp lidar_model.cpp lidar_simulator.cpp imu_simulator.cpp
    gps_simulator.cpp scenario_designs.cpp scenario.cpp recording.cpp
  DEPS liosam_core liosam_io liosam_output spdlog::spdlog fmt::fmt Eigen3::Eigen TBB::tbb ${GeographicLib_LIBRARIES})
target_include_directories(liosam_sim SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})

liosam_test(sim_test
  SOURCES signal_test.cpp world_test.cpp trajectory_test.cpp scan_test.cpp sensors_test.cpp
    recording_test.cpp degeneracy_test.cpp
  DEPS liosam_sim)

liosam_benchmark(sim_benchmark
  SOURCES sim_benchmark.cpp
  DEPS liosam_sim)
