# Tests: unit/ (GoogleTest), integration/ (end to end on the simulated world), ui/ (the window:
# GoogleTest for its model, Qt Test for the window), bench/ (Google Benchmark, run by
# scripts/bench, smoke-run by ctest).
#
# Every ctest test carries labels (docs/testing.md, "Test labels"): its folder's kind, one of
#   unit         fast tests of one area (the inner loop: scripts/test -L unit)
#   integration  whole runs on the simulated world, the headless and replay commands
#   gui          the Qt widgets (offscreen)
#   bench        a benchmark binary run once, briefly, to prove it still runs
#   fuzz         generated or fuzzed inputs, briefly (the long runs are commands of their own)
# and any of the traits given in LABELS
#   slow         takes tens of seconds under ASan (seed batches, camera-driven end-to-end runs,
#                the replay suite); scheduled first (COST) so that they overlap the short ones
#   realtime     runs threads on the wall clock (worker, vision thread, recorder): proven on a
#                loaded machine with scripts/with-cpu-hogs
#   slurm        starts a private one-node Slurm cluster (root, slurm-wlm and munge, which
#                scripts/test installs) for the study commands
# A folder sets its kind once, before declaring its tests: set(HANDOVER_TEST_KIND unit). The kind
# becomes the folder's LABELS directory property (ctest gives it to every test of the folder, also
# to those gtest_discover_tests finds at build time); the traits are set on the tests themselves.
include(GoogleTest)

set(HANDOVER_TEST_KINDS unit integration gui bench fuzz)
set(HANDOVER_TEST_TRAITS slow realtime slurm)

# The environment of every test: Qt's offscreen platform, and one OpenMP thread (ViSP and OpenCV
# parallelise the camera's image work with OpenMP; ctest already runs two tests at a time on the
# two cores, and the extra threads only spun: the camera-driven tests took 2.5 times the CPU).
set(HANDOVER_TEST_ENVIRONMENT QT_QPA_PLATFORM=offscreen OMP_NUM_THREADS=1)

# handover_test_labels(OUT [TRAIT ...]): checks the folder's kind and the traits, labels the folder
# with its kind, and returns kind and traits.
function(handover_test_labels out)
  if(NOT HANDOVER_TEST_KIND IN_LIST HANDOVER_TEST_KINDS)
    message(FATAL_ERROR "tests in ${CMAKE_CURRENT_SOURCE_DIR} need a kind: "
      "set(HANDOVER_TEST_KIND <one of ${HANDOVER_TEST_KINDS}>) before declaring them")
  endif()
  foreach(trait IN LISTS ARGN)
    if(NOT trait IN_LIST HANDOVER_TEST_TRAITS)
      message(FATAL_ERROR "unknown test label \"${trait}\" in LABELS (traits: "
        "${HANDOVER_TEST_TRAITS}; the kind comes from HANDOVER_TEST_KIND)")
    endif()
  endforeach()
  # The executables of each kind, for its build target handover_tests_<kind> (scripts/test -L
  # <kind> builds only that).
  set_property(GLOBAL APPEND PROPERTY HANDOVER_TESTS_${HANDOVER_TEST_KIND} ${HANDOVER_TEST_TARGET})
  get_property(folder_labels DIRECTORY PROPERTY LABELS)
  if(NOT HANDOVER_TEST_KIND IN_LIST folder_labels)
    set_property(DIRECTORY APPEND PROPERTY LABELS ${HANDOVER_TEST_KIND})
  endif()
  set(${out} ${HANDOVER_TEST_KIND} ${ARGN} PARENT_SCOPE)
endfunction()

# The expected cost of a test with these labels: ctest starts the costly ones first (a fresh clone
# has no timing history of its own).
function(handover_test_cost out labels)
  set(cost 1)
  if("integration" IN_LIST labels OR "gui" IN_LIST labels)
    set(cost 10)
  endif()
  if("slow" IN_LIST labels)
    set(cost 100)
  endif()
  set(${out} ${cost} PARENT_SCOPE)
endfunction()

# handover_add_test(NAME name COMMAND command... [LABELS trait...] [TIMEOUT s]): add_test with
# the labels, the scheduling cost and Qt's offscreen platform, for tests that are not GoogleTest
# binaries (benchmark smoke runs, Qt Test executables, scripts).
function(handover_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "COMMAND;LABELS" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_COMMAND)
    message(FATAL_ERROR "handover_add_test: NAME and COMMAND are required")
  endif()
  list(GET ARG_COMMAND 0 HANDOVER_TEST_TARGET)
  if(NOT TARGET ${HANDOVER_TEST_TARGET})
    set(HANDOVER_TEST_TARGET "")
  endif()
  handover_test_labels(labels ${ARG_LABELS})
  handover_test_cost(cost "${labels}")
  add_test(NAME ${ARG_NAME} COMMAND ${ARG_COMMAND})
  set_tests_properties(${ARG_NAME} PROPERTIES LABELS "${labels}" COST ${cost}
    ENVIRONMENT "${HANDOVER_TEST_ENVIRONMENT}")
  if(ARG_TIMEOUT)
    set_tests_properties(${ARG_NAME} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
  endif()
endfunction()

# handover_add_gtest(NAME SOURCES... LIBS ... [LABELS trait...] [TIMEOUT s] [ONE_PROCESS]): one
# GoogleTest executable registered with ctest, one ctest test per test case, labelled as above.
# ONE_PROCESS: one ctest test for the whole binary instead, for suites whose fixture (e.g. a
# recorded simulated run in SetUpTestSuite) is too costly to repeat per case.
# The build's folders (resources, target images): "build_paths.hpp" (HANDOVER_RESOURCE_DIR,
# HANDOVER_TARGET_DIR as const char*).
function(handover_add_gtest name)
  cmake_parse_arguments(ARG "ONE_PROCESS" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set(HANDOVER_TEST_TARGET ${name})
  handover_test_labels(labels ${ARG_LABELS})
  handover_test_cost(cost "${labels}")
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gmock GTest::gtest_main
    handover_build_paths handover_warnings)
  handover_use_precompiled_headers(${name})
  set(timeout "")
  if(ARG_TIMEOUT)
    set(timeout TIMEOUT ${ARG_TIMEOUT})
  endif()
  if(ARG_ONE_PROCESS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${labels}" COST ${cost}
      ENVIRONMENT "${HANDOVER_TEST_ENVIRONMENT}" ${timeout})
    return()
  endif()
  # Only single values pass through gtest_discover_tests' PROPERTIES (it splits lists): the
  # labels and the environment are set by a script that ctest includes after the discovered
  # tests, on their list. (A test whose name has a bracket is left out of that list by CMake; it
  # still gets its folder's kind.)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS
    PROPERTIES COST ${cost} ${timeout})
  set(properties_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_properties.cmake")
  file(WRITE "${properties_script}"
    "# Generated by handover_add_gtest: the labels and environment of ${name}'s tests.\n"
    "if(${name}_TESTS)\n"
    "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${labels}\"\n"
    "    ENVIRONMENT \"${HANDOVER_TEST_ENVIRONMENT}\")\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${properties_script}")
endfunction()

# The build's folders for the tests (tests/support/build_paths.hpp): one generated source in a
# small library, so that only it holds this checkout's absolute paths (in -D definitions or a
# generated header they made every test translation unit of another clone miss the ccache).
# The program's path is a generator expression: configure_file fills in the folders, then
# file(GENERATE) the path of handover-studio.
set(HANDOVER_UI_ARTIFACTS "${CMAKE_CURRENT_BINARY_DIR}/ui/artifacts")
set(HANDOVER_STUDIO_BINARY_GENEX "$<TARGET_FILE:handover-studio>")
set(HANDOVER_WSG_PEER_BINARY_GENEX "$<TARGET_FILE:wsg-peer>")
set(HANDOVER_SUNTOUCH_PEER_BINARY_GENEX "$<TARGET_FILE:suntouch-peer>")
set(HANDOVER_WORLD_PEER_BINARY_GENEX "$<TARGET_FILE:world-peer>")
configure_file(support/build_paths.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/generated/build_paths.cpp.in"
  @ONLY)
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/generated/build_paths.cpp"
  INPUT "${CMAKE_CURRENT_BINARY_DIR}/generated/build_paths.cpp.in")
add_library(handover_build_paths STATIC "${CMAKE_CURRENT_BINARY_DIR}/generated/build_paths.cpp")
target_include_directories(handover_build_paths PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/support")
target_link_libraries(handover_build_paths PUBLIC handover_build_folders PRIVATE handover_warnings)

# Counting global operator new for the "allocates nothing" tests.
add_library(handover_allocation_counter STATIC support/allocation_counter.cpp)
target_include_directories(handover_allocation_counter PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(handover_allocation_counter PRIVATE handover_warnings)

add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(ui)
add_subdirectory(hardware)
add_subdirectory(fuzz)
if(HANDOVER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# handover_tests_<kind>: every test executable of that kind (scripts/test -L unit builds only
# handover_tests_unit, not the integration tests' binaries).
foreach(kind IN LISTS HANDOVER_TEST_KINDS)
  get_property(executables GLOBAL PROPERTY HANDOVER_TESTS_${kind})
  add_custom_target(handover_tests_${kind})
  if(executables)
    add_dependencies(handover_tests_${kind} ${executables})
  endif()
endforeach()
