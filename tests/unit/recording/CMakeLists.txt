# Unit tests of the recording area: write/read round trip, damaged files, the threaded recorder
# under load, and replays that reproduce or move the recorded transitions.
handover_add_gtest(test_recording SOURCES test_recording_io.cpp LIBS handover_recording)
# The recorder's own thread drains the ring while a producer pushes: asserted on what was written
# and counted, never on how fast.
handover_add_gtest(test_recorder SOURCES test_recorder.cpp LIBS handover_recording
  LABELS realtime)
handover_add_gtest(test_recording_replay SOURCES test_replay.cpp LIBS handover_recording)
