# Tests: unit/ (GoogleTest), bench/ (Google Benchmark, run by scripts/bench, smoke-run by ctest).
include(GoogleTest)

# handover_add_gtest(NAME SOURCES... LIBS ...): one GoogleTest executable registered with ctest.
# ONE_PROCESS: one ctest test for the whole binary instead of one per test case, for suites whose
# fixture (e.g. a recorded simulated run in SetUpTestSuite) is too costly to repeat per case.
function(handover_add_gtest name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main
    handover_warnings)
  target_compile_definitions(${name} PRIVATE HANDOVER_RESOURCE_DIR="${HANDOVER_RESOURCE_DIR}")
  if(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
      PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
endfunction()

# Counting global operator new for the "allocates nothing" tests.
add_library(handover_allocation_counter STATIC support/allocation_counter.cpp)
target_include_directories(handover_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(handover_allocation_counter PRIVATE handover_warnings)

add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(ui)
if(HANDOVER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
