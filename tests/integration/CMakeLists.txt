# End-to-end tests: every shipped scenario through the task controller on the simulated world,
# the headless and replay commands. Labelled `integration`; the longest also `slow`
# (docs/testing.md, "Test labels").
set(HANDOVER_TEST_KIND integration)

# A tool for exploring the shipped scenarios by hand (not a test).
add_executable(explore_e2e explore_e2e.cpp)
target_link_libraries(explore_e2e PRIVATE handover_app handover_build_paths handover_warnings)
handover_use_precompiled_headers(explore_e2e)

# Each shipped scenario's sequence runs once per process and is shared by the cases that read it.
handover_add_gtest(test_end_to_end SOURCES test_end_to_end.cpp LIBS handover_app handover_headless
  LABELS slow TIMEOUT 600)

# The score of docs/method.md §8 on synthetic record streams.
handover_add_gtest(test_run_metrics SOURCES test_run_metrics.cpp LIBS handover_headless)

# The operator at the worst moment: a hold while closing, random operators over every shipped
# scenario (docs/safety.md), the operator script's syntax.
handover_add_gtest(test_operator_actions SOURCES test_operator_actions.cpp LIBS handover_headless
  LABELS slow)

# A sample no sensor can produce: a recording with ten rows of 1e300 N replayed.
handover_add_gtest(test_implausible_samples SOURCES test_implausible_samples.cpp
  LIBS handover_headless handover_recording LABELS slow)

# The headless command: errors, a short real batch and its report.
handover_add_gtest(test_headless_cli SOURCES test_headless_cli.cpp LIBS handover_headless)
handover_add_gtest(test_record_replay_sim SOURCES test_record_replay_sim.cpp
  LIBS handover_headless handover_recording LABELS slow)
handover_add_gtest(test_task_allocation SOURCES test_task_allocation.cpp
  LIBS handover_app handover_allocation_counter)

# The --replay command on a real recorded run: same transitions, moved transitions, bad input.
handover_add_gtest(test_replay_cli ONE_PROCESS SOURCES test_replay_cli.cpp LIBS handover_headless
  LABELS slow)

# A reduced seed batch of each shipped H2R → R2H scenario: no drops, no premature releases.
handover_add_gtest(test_batch SOURCES test_batch.cpp LIBS handover_headless LABELS slow
  TIMEOUT 900)

# Seed batches as a library (headless/seed_batch): threads, cancel, recordings, the report (short
# R2H runs, 5 to 15 s a case under ASan).
handover_add_gtest(test_seed_batch SOURCES test_seed_batch.cpp LIBS handover_headless LABELS slow)

# Bumps by a hand that does not hold the object, in Wait and while sharing.
handover_add_gtest(test_disturbances SOURCES test_disturbances.cpp LIBS handover_app)

# docs/method.md §6 live: the measured fingertip noise refuses the handover or keeps the object.
handover_add_gtest(test_force_noise SOURCES test_force_noise.cpp LIBS handover_app)

# The task's watchdog: silent sensor, device faults, deadline streak, e-stop → safe hold.
handover_add_gtest(test_task_watchdog SOURCES test_task_watchdog.cpp LIBS handover_app)
# The run's parameters reach its controller (the limit-surface table of contact.pressure_exponent).
handover_add_gtest(test_task_parameters SOURCES test_task_parameters.cpp
  LIBS handover_app handover_headless handover_recording)

# The task's camera servo (H2R, R2R receiver) loads the objects' target images (rendered at
# build time).
foreach(test_target test_end_to_end test_headless_cli test_record_replay_sim test_task_allocation
        explore_e2e test_replay_cli test_batch test_task_watchdog test_seed_batch test_force_noise)
  add_dependencies(${test_target} handover_object_targets)
endforeach()

# The vision stage wired to the task: the real-time vision thread (label realtime: proven on a
# loaded machine), object lost, stale outputs counted.
handover_add_gtest(test_vision_wiring SOURCES test_vision_wiring.cpp LIBS handover_runtime handover_app
  LABELS realtime)
add_dependencies(test_vision_wiring handover_object_targets)

# The window's live run: lockstep speeds, the owner's ring, finish() and its recording.
handover_add_gtest(test_live_run SOURCES test_live_run.cpp LIBS handover_session handover_headless)
add_dependencies(test_live_run handover_object_targets)

# Studies on the simulated world: a two-point grid in one process and in three shards, their
# merge, refused merges, a stop, the CSV, the commands' usage errors (app/study).
handover_add_gtest(test_study ONE_PROCESS SOURCES test_study.cpp LIBS handover_study LABELS slow)

# `handover-studio --study` as a process: Ctrl-C keeps a valid partial report, a second SIGTERM
# abandons the runs in progress.
handover_add_gtest(test_study_signals SOURCES test_study_signals.cpp LIBS handover_app Qt6::Core)
add_dependencies(test_study_signals handover-studio)

# A study on a real single-node Slurm cluster started by the test: scripts/study-slurm's job array
# of shards and its merge job equal the study run in one process.
handover_add_gtest(test_study_slurm SOURCES test_study_slurm.cpp LIBS handover_study
  LABELS slow slurm TIMEOUT 900)
add_dependencies(test_study_slurm handover-studio)
