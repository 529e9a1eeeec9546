# The SUNTouch host pipeline without a device (drivers/suntouch).
set(HANDOVER_TEST_KIND unit)
handover_add_gtest(test_suntouch_pipeline SOURCES test_suntouch_pipeline.cpp LIBS handover_suntouch)
