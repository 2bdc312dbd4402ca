add_executable(liosam_cli main.cpp run_command.cpp simulate_command.cpp eval_command.cpp demo_command.cpp
  fault_command.cpp)
target_link_libraries(liosam_cli PRIVATE liosam liosam_sim liosam_eval liosam_faults CLI11::CLI11 spdlog::spdlog)
target_compile_options(liosam_cli PRIVATE -Wall -Wextra)
set_target_properties(liosam_cli PROPERTIES OUTPUT_NAME liosam)

if(LIOSAM_BUILD_TESTS)
  add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:liosam_cli>)
  set_tests_properties(cli_bad_input PROPERTIES TIMEOUT 300)
endif()
