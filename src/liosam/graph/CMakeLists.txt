liosam_module(graph
  SOURCES
    information.cpp
    between_factor.cpp
    gps_factor.cpp
    tilt_factor.cpp
    pose_graph.cpp
    covariance_tracker.cpp
    gps_converter.cpp
    gps_gate.cpp
    scan_context.cpp
    loop_closure.cpp
    graph_export.cpp
    global_graph.cpp
  DEPS liosam_core liosam_imu liosam_registration liosam_odometry liosam_output liosam_geographiclib
       Ceres::ceres spdlog::spdlog fmt::fmt)

liosam_test(graph_test
  SOURCES
    factors_test.cpp
    pose_graph_test.cpp
    gps_converter_test.cpp
    gps_gate_test.cpp
    global_graph_test.cpp
    scan_context_test.cpp
    loop_closure_test.cpp
    loop_verification_test.cpp
    sim_keyframes.cpp
    ../registration/test_scene.cpp
  DEPS liosam_graph liosam_sim liosam_frontend
  TIMEOUT 120)

liosam_benchmark(graph_benchmark
  SOURCES graph_benchmark.cpp sim_keyframes.cpp
  DEPS liosam_graph liosam_sim liosam_frontend)
