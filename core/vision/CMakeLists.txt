# handover_vision: keypoints, rigid fit (Eq. 6), outlier removal (Eq. 7), reference (Eq. 5) and servo (Eq. 4); filled by the visual-servo issue.
add_library(handover_vision INTERFACE)
target_link_libraries(handover_vision INTERFACE handover_core)
