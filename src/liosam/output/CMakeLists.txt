liosam_module(output
  SOURCES trajectory_file.cpp pcd_file.cpp g2o_file.cpp json_file.cpp progress_bar.cpp
          resource_usage.cpp keyframe_cloud_file.cpp
  DEPS liosam_core nlohmann_json::nlohmann_json)
liosam_test(output_test
  SOURCES trajectory_file_test.cpp map_files_test.cpp keyframe_cloud_file_test.cpp
  DEPS liosam_output)
