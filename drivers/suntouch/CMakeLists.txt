# handover_suntouch: the SUNTouch fingertip sensors over USB serial — frame decoding, spike
# rejection, bias, calibration to the 6-D wrench, 50 Hz low-pass, the fingertip-sensor port.
find_package(Threads REQUIRED)
add_library(handover_suntouch STATIC
  taxel_frame.cpp
  fingertip_calibration.cpp
  serial_link.cpp
  suntouch_fingertips.cpp
)
target_link_libraries(handover_suntouch PUBLIC handover_drivers Threads::Threads
  PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_suntouch)
