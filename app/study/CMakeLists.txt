# handover_study: study files (scenarios × parameter grid × seeds), their runs and shards, the
# study report and its merge, and the `--study` / `--merge` commands of handover-studio.
add_library(handover_study STATIC
  study_command.cpp
  study_file.cpp
  study_report.cpp
)
target_include_directories(handover_study PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(handover_study PRIVATE HANDOVER_VERSION="${PROJECT_VERSION}")
target_link_libraries(handover_study PUBLIC handover_headless handover_app Qt6::Core
  PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_study)
