liosam_module(output
  SOURCES trajectory_file.cpp
  DEPS liosam_core)
liosam_test(output_test
  SOURCES trajectory_file_test.cpp
  DEPS liosam_output)
