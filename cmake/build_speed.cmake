# Build speed without changing what is built: ccache as the compiler launcher when it is installed
# (configured so that two clones of the project share its entries), the fastest linker that
# Debian ships and g++ accepts (mold, then lld, then the default), and --as-needed. Included by
# the top-level CMakeLists.txt before any target is declared. Every choice is printed and can be
# overridden.

# --- ccache ---------------------------------------------------------------------------------------
# The cache itself lives outside the checkout (ccache's default, ~/.cache/ccache, or CCACHE_DIR):
# a fresh clone, CI on the same machine and every build folder reuse it. base_dir makes the
# absolute paths of this checkout relative in the hash, and hash_dir off keeps the build folder out
# of it, so a clone in another folder hits the same entries (its debug information then names the
# folder of the clone that filled the cache). pch_defines,time_macros let ccache cache translation
# units that use the precompiled headers (cmake/precompiled_headers.cmake).
option(HANDOVER_CCACHE "Use ccache as the compiler launcher when it is installed" ON)
if(HANDOVER_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(HANDOVER_CCACHE_PROGRAM ccache)
  if(HANDOVER_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER
      "${CMAKE_COMMAND}" -E env
      "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}" CCACHE_NOHASHDIR=1
      "CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime"
      "${HANDOVER_CCACHE_PROGRAM}")
    message(STATUS "Compiler launcher: ${HANDOVER_CCACHE_PROGRAM}")
  else()
    message(STATUS "Compiler launcher: none (ccache not installed)")
  endif()
endif()

# --- linker ---------------------------------------------------------------------------------------
# auto: mold if g++ links with it, else lld, else the default (GNU ld). The project's executables
# link Qt, OpenCV, ViSP, Ceres and the sanitizer runtimes: GNU ld takes seconds for each of them.
set(HANDOVER_LINKER "auto" CACHE STRING "Linker for g++ -fuse-ld: auto, mold, lld, gold or default")
set_property(CACHE HANDOVER_LINKER PROPERTY STRINGS auto mold lld gold default)
include(CheckLinkerFlag)
set(_handover_linker "")
if(HANDOVER_LINKER STREQUAL "auto")
  foreach(_candidate mold lld)
    check_linker_flag(CXX "-fuse-ld=${_candidate}" HANDOVER_LINKER_${_candidate}_WORKS)
    if(HANDOVER_LINKER_${_candidate}_WORKS)
      set(_handover_linker ${_candidate})
      break()
    endif()
  endforeach()
elseif(NOT HANDOVER_LINKER STREQUAL "default")
  check_linker_flag(CXX "-fuse-ld=${HANDOVER_LINKER}" HANDOVER_LINKER_${HANDOVER_LINKER}_WORKS)
  if(NOT HANDOVER_LINKER_${HANDOVER_LINKER}_WORKS)
    message(FATAL_ERROR "HANDOVER_LINKER=${HANDOVER_LINKER}: g++ cannot link with "
      "-fuse-ld=${HANDOVER_LINKER} (is the Debian package installed?)")
  endif()
  set(_handover_linker ${HANDOVER_LINKER})
endif()
if(_handover_linker)
  add_link_options("-fuse-ld=${_handover_linker}")
  message(STATUS "Linker: ${_handover_linker}")
else()
  message(STATUS "Linker: the compiler's default")
endif()

# --as-needed: an executable records only the shared libraries it uses. Without it every test
# binary loaded the whole ViSP/OpenCV/Ceres/Qt closure (≈ 300 libraries, because handover_core
# carries them as usage requirements): 0.6 s of dynamic loading per test process under ASan, paid
# by each of the ≈ 250 ctest processes; with it a unit test of the state machines loads 8 and
# starts in 0.1 s.
option(HANDOVER_AS_NEEDED "Link with --as-needed" ON)
if(HANDOVER_AS_NEEDED)
  add_link_options(LINKER:--as-needed)
  message(STATUS "Linking with --as-needed")
endif()
