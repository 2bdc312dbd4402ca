add_executable(liosam main.cpp run_command.cpp simulate_command.cpp eval_command.cpp demo_command.cpp)
target_link_libraries(liosam PRIVATE liosam_pipeline liosam_sim liosam_eval CLI11::CLI11 spdlog::spdlog)
target_compile_options(liosam PRIVATE -Wall -Wextra)
