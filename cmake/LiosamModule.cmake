# liosam_module(NAME SOURCES ... DEPS ...): one static library per layer of the pipeline,
# named liosam_NAME, with src/ on the include path so headers read "liosam/NAME/x.hpp".
function(liosam_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS" ${ARGN})
  add_library(liosam_${name} STATIC ${M_SOURCES})
  target_include_directories(liosam_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(liosam_${name} PUBLIC ${M_DEPS})
  target_compile_options(liosam_${name} PRIVATE -Wall -Wextra)
  set_target_properties(liosam_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

# liosam_test(NAME SOURCES ... DEPS ...): a GoogleTest executable registered with CTest.
function(liosam_test name)
  if(NOT LIOSAM_BUILD_TESTS)
    return()
  endif()
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_DEPS} GTest::gtest GTest::gtest_main)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${T_TIMEOUT})
endfunction()

# liosam_benchmark(NAME SOURCES ... DEPS ...): a Google Benchmark program (not run by CTest).
function(liosam_benchmark name)
  if(NOT LIOSAM_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(B "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_DEPS} benchmark::benchmark)
endfunction()
