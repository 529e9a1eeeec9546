# Precompiled headers for the third-party headers that nearly every translation unit parses
# (Eigen, Qt Core, GoogleTest/GoogleMock, the standard library). Each set is compiled once per
# configuration, in a small host target, and reused by every target of its level (REUSE_FROM):
# four .gch files in all instead of one per target.
#   core      the standard library, Eigen Core and Geometry      (core/, drivers/: no Qt)
#   app       core + Qt Core (strings, files, JSON)              (app/ and its executables)
#   test_core core + GoogleTest/GoogleMock                       (tests of core-level libraries)
#   test_app  app + GoogleTest/GoogleMock                        (every other test)
# A test translation unit compiles faster with them (docs/testing.md, "Build and test times").
# Ceres, ViSP and OpenCV are not in the sets: each is parsed by a handful of files only, and with
# them the .gch grows to hundreds of MB and costs more to load in every translation unit than it
# saves. So the ViSP C++20 compatibility header (top-level CMakeLists.txt) is never
# precompiled: every file that includes ViSP still finds the patched vpArray2D.h first.
# Only angle-bracket headers are listed, so the generated cmake_pch.hxx holds no path of this
# checkout (ccache then shares the .gch and its users between clones). -Winvalid-pch with -Werror
# makes a precompiled header that g++ cannot use a build error, not a silently slower build.
# HANDOVER_PCH=OFF builds without them (to check that every file includes what it uses).
option(HANDOVER_PCH "Use precompiled headers for the third-party headers" ON)

set(_handover_pch_core <algorithm> <array> <atomic> <chrono> <cmath> <cstdint> <cstdio> <cstring>
  <functional> <limits> <memory> <optional> <span> <stdexcept> <string> <vector>
  <Eigen/Core> <Eigen/Geometry>)
set(_handover_pch_qt <QDir> <QFile> <QJsonArray> <QJsonDocument> <QJsonObject> <QJsonValue>
  <QString> <QStringList>)
set(_handover_pch_gtest <gtest/gtest.h> <gmock/gmock.h>)

if(HANDOVER_PCH)
  set(_handover_pch_host_source "${CMAKE_CURRENT_LIST_DIR}/pch_host.cpp")
  # One host per set: an object library compiling an empty file with the set's headers and the
  # same options, definitions and include folders as the targets that reuse it.
  function(_handover_pch_host name)
    cmake_parse_arguments(ARG "" "" "HEADERS;LIBS" ${ARGN})
    add_library(${name} OBJECT "${_handover_pch_host_source}")
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} handover_warnings)
    target_precompile_headers(${name} PRIVATE ${ARG_HEADERS})
  endfunction()
  _handover_pch_host(handover_pch_core HEADERS ${_handover_pch_core} LIBS Eigen3::Eigen)
  _handover_pch_host(handover_pch_app HEADERS ${_handover_pch_core} ${_handover_pch_qt}
    LIBS Eigen3::Eigen Qt6::Core)
  _handover_pch_host(handover_pch_test_core HEADERS ${_handover_pch_core} ${_handover_pch_gtest}
    LIBS Eigen3::Eigen GTest::gtest GTest::gmock)
  _handover_pch_host(handover_pch_test_app
    HEADERS ${_handover_pch_core} ${_handover_pch_qt} ${_handover_pch_gtest}
    LIBS Eigen3::Eigen Qt6::Core GTest::gtest GTest::gmock)
endif()

# The libraries below which a target needs no Qt (core, drivers, test support without Qt).
set(HANDOVER_CORE_LEVEL_LIBRARIES handover_core handover_fsm handover_vision handover_drivers
  handover_sim handover_sim_camera handover_wsg handover_suntouch handover_camera
  handover_virtual_arm handover_controller handover_runtime handover_camera_servo
  handover_allocation_counter benchmark::benchmark)

# handover_use_precompiled_headers(TARGET [LEVEL core|app]): TARGET reuses its level's set (tests:
# the test_ variant). Without LEVEL it is app when any library TARGET links is above the core
# level or Qt (and so brings Qt), else core.
function(handover_use_precompiled_headers target)
  if(NOT HANDOVER_PCH)
    return()
  endif()
  cmake_parse_arguments(ARG "" "LEVEL" "" ${ARGN})
  set(level ${ARG_LEVEL})
  if(NOT level)
    set(level core)
    get_target_property(libraries ${target} LINK_LIBRARIES)
    foreach(library IN LISTS libraries)
      if(library MATCHES "^Qt6::" OR (library MATCHES "^handover_"
         AND NOT library IN_LIST HANDOVER_CORE_LEVEL_LIBRARIES
         AND NOT library MATCHES "^handover_(warnings|visp|build_paths)$"))
        set(level app)
      endif()
    endforeach()
  endif()
  get_target_property(gtest_libraries ${target} LINK_LIBRARIES)
  if("GTest::gtest" IN_LIST gtest_libraries)
    set(level test_${level})
  endif()
  target_precompile_headers(${target} REUSE_FROM handover_pch_${level})
endfunction()
