# handover_wsg: the Weiss WSG-50 / WSG-32 driver — protocol, TCP link, typed commands and the
# gripper port running the paper's 50 Hz fast mode (resources/hardware/wsg_fast_mode.lua).
find_package(Threads REQUIRED)
add_library(handover_wsg STATIC
  wsg_protocol.cpp
  wsg_connection.cpp
  wsg_client.cpp
  wsg_gripper.cpp
)
target_link_libraries(handover_wsg PUBLIC handover_drivers Threads::Threads PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_wsg)
