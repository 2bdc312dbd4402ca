liosam_module(core
  SOURCES config.cpp config_keys.cpp
  DEPS Eigen3::Eigen yaml-cpp spdlog::spdlog fmt::fmt)
liosam_test(core_test
  SOURCES config_test.cpp so3_test.cpp huge_page_allocator_test.cpp rounding_test.cpp
  DEPS liosam_core)
