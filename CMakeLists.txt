# Handover Studio: top-level build. Finds every dependency of the design once, here, so that the
# folders below only declare their targets.
cmake_minimum_required(VERSION 3.25)
project(HandoverStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(HANDOVER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HANDOVER_BUILD_TESTS "Build the tests" ON)
option(HANDOVER_BUILD_BENCHMARKS "Build the Google Benchmark suite" ON)

# ccache and the faster linker (cmake/build_speed.cmake); batches of sources (cmake/unity_build.cmake).
include(cmake/build_speed.cmake)
include(cmake/unity_build.cmake)

# --- dependencies (all from Debian 12 packages; scripts/common.sh installs them) ---------------
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Svg Test)
find_package(QCustomPlotQt6 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(VISP 3.5 REQUIRED COMPONENTS visp_core visp_vs visp_vision visp_klt visp_robot)
# VISPConfig.cmake sets CMAKE_CXX_STANDARD to its own (17): the project stays on C++20.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc features2d imgcodecs videoio)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# ViSP exports plain variables, not targets: wrap them in one interface target whose headers are
# treated as system headers (their warnings are not ours).
add_library(handover_visp INTERFACE)
target_include_directories(handover_visp SYSTEM INTERFACE ${VISP_INCLUDE_DIRS})
target_link_libraries(handover_visp INTERFACE ${VISP_LIBRARIES})

# ViSP 3.5's vpArray2D.h declares its constructors and destructor as `vpArray2D<Type>(…)`, which
# C++20 forbids (g++ 12 rejects every ViSP header that includes it). Without editing the system
# or copying ViSP into the repo: derive a corrected header from the installed one at configure
# time (only those declarations change) and put it before ViSP's include directory, for every
# target that uses ViSP (they all link handover_visp).
set(HANDOVER_VISP_COMPAT_DIR "${CMAKE_BINARY_DIR}/visp_cxx20")
find_file(HANDOVER_VISP_ARRAY2D visp3/core/vpArray2D.h PATHS ${VISP_INCLUDE_DIRS} NO_DEFAULT_PATH)
if(NOT HANDOVER_VISP_ARRAY2D)
  message(FATAL_ERROR "visp3/core/vpArray2D.h not found in VISP_INCLUDE_DIRS=${VISP_INCLUDE_DIRS}")
endif()
file(READ "${HANDOVER_VISP_ARRAY2D}" _array2d)
string(REPLACE "vpArray2D<Type>(" "vpArray2D(" _array2d "${_array2d}")
string(REPLACE "~vpArray2D<Type>()" "~vpArray2D()" _array2d "${_array2d}")
file(WRITE "${CMAKE_BINARY_DIR}/vpArray2D.h.in" "${_array2d}")
configure_file("${CMAKE_BINARY_DIR}/vpArray2D.h.in"
  "${HANDOVER_VISP_COMPAT_DIR}/visp3/core/vpArray2D.h" COPYONLY)  # rewritten only on change
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${HANDOVER_VISP_ARRAY2D}")
target_include_directories(handover_visp SYSTEM BEFORE INTERFACE "${HANDOVER_VISP_COMPAT_DIR}")

# The Debian QCustomPlot package only ships the "NONE" configuration: use it for every build type.
set_target_properties(QCustomPlotQt6::QCustomPlotQt6 PROPERTIES
  MAP_IMPORTED_CONFIG_RELEASE NONE MAP_IMPORTED_CONFIG_DEBUG NONE
  MAP_IMPORTED_CONFIG_RELWITHDEBINFO NONE)

# --- options applied to the project's own targets -----------------------------------------------
add_library(handover_warnings INTERFACE)
target_compile_options(handover_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror
  # g++ 12 at -O3 reports false -Wrestrict overlaps inside std::string's own code (GCC bug
  # 105329); it is not a finding about our code.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  # The same family at -O3 (release): std::string built from or assigned a literal is reported
  # as -Warray-bounds / -Wstringop-overflow / -Wstringop-overread inside char_traits (GCC bugs 105651, 106199); which
  # files trip it depends on inlining, not on their code. The sanitizer build (-O1) keeps both.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<CONFIG:Release>>:-Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread>)
if(HANDOVER_SANITIZE)
  target_compile_options(handover_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(handover_warnings INTERFACE -fsanitize=address,undefined)
endif()

# Precompiled third-party headers, reused by every target of a level (handover_pch_* targets).
include(cmake/precompiled_headers.cmake)

set(HANDOVER_RESOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/resources")

add_subdirectory(core)
add_subdirectory(drivers)
add_subdirectory(app)
add_subdirectory(ui)

if(HANDOVER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The controller and the hardware rig stand without the simulated world and its camera renderer.
include(cmake/link_checks.cmake)
handover_forbid_links(handover_controller handover_sim handover_sim_camera)
handover_forbid_links(handover_hardware handover_sim handover_sim_camera)
handover_forbid_links(handover_recording handover_sim handover_sim_camera)

# Unity build (HANDOVER_UNITY_BUILD): every target is declared by now.
handover_targets_below("${CMAKE_SOURCE_DIR}" handover_all_targets)
handover_unity_build(${handover_all_targets})
