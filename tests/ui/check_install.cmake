# `cmake --install` into a scratch prefix: the program, its resources and target images beside
# it, the desktop entry and the icon; the installed program finds its resources (--demo).
# cmake -DBUILD_DIR=… -DPREFIX=… -P check_install.cmake
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}"
  RESULT_VARIABLE result OUTPUT_QUIET)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${result})")
endif()
foreach(path
    bin/handover-studio
    share/applications/handover-studio.desktop
    share/icons/hicolor/scalable/apps/handover-studio.svg
    share/handover-studio/parameters.json
    share/handover-studio/objects.json
    share/handover-studio/scenarios/h2r_r2h_object_A.json
    share/handover-studio/studies/h2r_r2h_guard_thresholds.json
    share/handover-studio/targets/object_A.hvt)
  if(NOT EXISTS "${PREFIX}/${path}")
    message(FATAL_ERROR "not installed: ${PREFIX}/${path}")
  endif()
endforeach()
file(READ "${PREFIX}/share/applications/handover-studio.desktop" desktop)
foreach(line "Exec=handover-studio" "Icon=handover-studio" "Type=Application")
  string(FIND "${desktop}" "${line}" at)
  if(at LESS 0)
    message(FATAL_ERROR "the desktop entry lacks ${line}")
  endif()
endforeach()
# Run from elsewhere: the resources must come from the prefix, not from the source tree (the
# installed object database gets an object the source tree does not have).
file(READ "${PREFIX}/share/handover-studio/objects.json" objects)
string(REPLACE "\"id\": \"A\"" "\"id\": \"Z\"" objects "${objects}")
file(WRITE "${PREFIX}/share/handover-studio/objects.json" "${objects}")
execute_process(COMMAND "${PREFIX}/bin/handover-studio" --demo
  WORKING_DIRECTORY "${PREFIX}" RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "installed handover-studio --demo failed (${result}): ${err}")
endif()
string(FIND "${out}" "\nZ " at)
if(at LESS 0)
  message(FATAL_ERROR "installed handover-studio --demo did not read the prefix's objects.json: ${out}")
endif()
file(REMOVE_RECURSE "${PREFIX}")
