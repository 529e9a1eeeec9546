# The window's tests (label gui): the model classes (GoogleTest) and the window itself (Qt Test,
# offscreen), each Qt Test program one ctest. Screenshots they take go to
# <build>/tests/ui/artifacts.
set(HANDOVER_TEST_KIND gui)
file(MAKE_DIRECTORY "${HANDOVER_UI_ARTIFACTS}")  # tests/CMakeLists.txt names it (build_paths)

# Qt6::Test gives every program that links it QT_TESTCASE_BUILDDIR and QT_TESTCASE_SOURCEDIR, the
# absolute folders of this checkout, as definitions: each Qt Test file then missed the ccache in
# another clone (≈ 160 s of compiling on a warm cache). They serve QFINDTESTDATA, which these
# tests do not use (they find files through build_paths.hpp); drop them.
get_target_property(_qt_test_definitions Qt6::Test INTERFACE_COMPILE_DEFINITIONS)
list(FILTER _qt_test_definitions EXCLUDE REGEX "^QT_TESTCASE_(BUILD|SOURCE)DIR=")
set_target_properties(Qt6::Test PROPERTIES INTERFACE_COMPILE_DEFINITIONS "${_qt_test_definitions}")

handover_add_gtest(test_ui_model SOURCES test_ui_model.cpp LIBS handover_ui)

# handover_add_qtest(NAME SOURCES... [LABELS trait...]): a Qt Test program registered with ctest.
# The build's folders, the artefact folder and the program under test come from build_paths.hpp.
function(handover_add_qtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE handover_ui Qt6::Test handover_build_paths
    handover_warnings)
  add_dependencies(${name} handover_object_targets handover-studio)
  set(HANDOVER_TEST_TARGET ${name})
  handover_add_test(NAME ${name} COMMAND ${name} LABELS ${ARG_LABELS} TIMEOUT 900)
endfunction()

handover_add_qtest(test_window_basics SOURCES test_window_basics.cpp)
handover_add_qtest(test_window_parameters SOURCES test_window_parameters.cpp)
handover_add_qtest(test_window_control SOURCES test_window_control.cpp)
# Recordings (open, timeline, what-if, compare) and seed batches in the window.
handover_add_qtest(test_window_recordings SOURCES test_window_recordings.cpp LABELS slow)
# Figures from a real recording and a real study report, to PNG, PDF and SVG (ui/figures).
handover_add_qtest(test_figures SOURCES test_figures.cpp)
target_link_libraries(test_figures PRIVATE handover_study)
# The Hardware profile source on the stand-in devices of tests/hardware (wsg-peer, suntouch-peer):
# real sockets, pseudo-terminals and driver threads on the wall clock.
handover_add_qtest(test_window_hardware SOURCES test_window_hardware.cpp LABELS realtime)
target_include_directories(test_window_hardware PRIVATE ${CMAKE_SOURCE_DIR}/tests/hardware)
add_dependencies(test_window_hardware wsg-peer suntouch-peer)
# A whole camera-driven H2R → R2H run through the window.
handover_add_qtest(test_window_run SOURCES test_window_run.cpp LABELS slow)

# cmake --install: program, resources, targets, desktop entry and icon; the installed program
# finds its resources.
handover_add_test(NAME install_layout COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
  -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_check
  -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
