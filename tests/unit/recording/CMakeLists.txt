# Unit tests of the recording area: write/read round trip, damaged files, the threaded recorder
# under load, and replays that reproduce or move the recorded transitions.
handover_add_gtest(test_recording
  SOURCES test_recording_io.cpp test_recorder.cpp
  LIBS handover_recording)
# Qt's `emit` macro would clash with TickTask::emit() (runtime/tick_task.hpp).
target_compile_definitions(test_recording PRIVATE QT_NO_KEYWORDS)
handover_add_gtest(test_recording_replay SOURCES test_replay.cpp LIBS handover_recording)
target_compile_definitions(test_recording_replay PRIVATE QT_NO_KEYWORDS)
