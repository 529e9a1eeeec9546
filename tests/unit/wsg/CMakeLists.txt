# The WSG protocol and the host-side force loop, without sockets (drivers/wsg).
set(HANDOVER_TEST_KIND unit)
handover_add_gtest(test_wsg_protocol SOURCES test_wsg_protocol.cpp LIBS handover_wsg)
