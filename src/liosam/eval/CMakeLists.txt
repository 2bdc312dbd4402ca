liosam_module(eval
  SOURCES association.cpp alignment.cpp evaluate.cpp loop_check.cpp report.cpp svg_plot.cpp
  DEPS liosam_core liosam_output Eigen3::Eigen fmt::fmt)

liosam_test(eval_test
  SOURCES evaluate_test.cpp loop_check_test.cpp report_test.cpp
  DEPS liosam_eval)
