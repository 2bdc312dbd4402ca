liosam_module(io
  SOURCES ros_time.cpp point_field.cpp point_time.cpp pointcloud2_decoder.cpp
    pointcloud2_encoder.cpp bag_writer.cpp
    ros_conversions.cpp reorder_buffer.cpp bag_file.cpp bag_message.cpp bag_reader.cpp
  DEPS liosam_core liosam_ros1_bag spdlog::spdlog fmt::fmt Threads::Threads)
liosam_test(io_test
  SOURCES bag_writer_test.cpp pointcloud2_decoder_test.cpp bag_reader_test.cpp
    reorder_buffer_test.cpp ros_conversions_test.cpp ros_time_test.cpp prefetching_reader_test.cpp
  DEPS liosam_io)
liosam_test(io_fuzz_replay_test
  SOURCES fuzz_pointcloud2_test.cpp fuzz_pointcloud2.cpp fuzz_cloud_bytes.cpp
  DEPS liosam_io)
liosam_benchmark(pointcloud2_benchmark
  SOURCES pointcloud2_benchmark.cpp
  DEPS liosam_io)
