# handover_recording: recording runs (CSV + JSON sidecar, threaded recorder), reading them back,
# and replaying their sensor signals through a fresh estimator, state machine and grip controller.
add_library(handover_recording STATIC
  recording_format.cpp
  recording_writer.cpp
  recorder.cpp
  recording_reader.cpp
  replay.cpp
  camera_frame_recorder.cpp
)
target_include_directories(handover_recording PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(handover_recording PRIVATE HANDOVER_VERSION="${PROJECT_VERSION}")
target_link_libraries(handover_recording PUBLIC handover_controller handover_config handover_camera Qt6::Core
  PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_recording)
