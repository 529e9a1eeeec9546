# The window's tests: the model classes (GoogleTest) and the window itself (Qt Test, offscreen),
# each Qt Test program one ctest. Screenshots they take go to <build>/tests/ui/artifacts.
set(HANDOVER_UI_ARTIFACTS "${CMAKE_CURRENT_BINARY_DIR}/artifacts")
file(MAKE_DIRECTORY "${HANDOVER_UI_ARTIFACTS}")

handover_add_gtest(test_ui_model SOURCES test_ui_model.cpp LIBS handover_ui)

# handover_add_qtest(NAME SOURCES...): a Qt Test program registered with ctest (offscreen).
function(handover_add_qtest name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE handover_ui Qt6::Test handover_warnings)
  target_compile_definitions(${name} PRIVATE HANDOVER_RESOURCE_DIR="${HANDOVER_RESOURCE_DIR}"
    HANDOVER_TARGET_DIR="${HANDOVER_TARGET_DIR}"
    HANDOVER_UI_ARTIFACTS="${HANDOVER_UI_ARTIFACTS}"
    HANDOVER_STUDIO_BINARY="$<TARGET_FILE:handover-studio>")
  add_dependencies(${name} handover_object_targets handover-studio)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen" TIMEOUT 900)
endfunction()

handover_add_qtest(test_window_basics test_window_basics.cpp)
handover_add_qtest(test_window_parameters test_window_parameters.cpp)
handover_add_qtest(test_window_control test_window_control.cpp)
handover_add_qtest(test_window_run test_window_run.cpp)

# cmake --install: program, resources, targets, desktop entry and icon; the installed program
# finds its resources.
add_test(NAME install_layout COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
  -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_check -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
