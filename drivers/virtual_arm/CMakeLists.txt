#handover_virtual_arm : a kinematic arm in the handover plane behind the arm port, for the
#simulated world and for a rig whose arm has no driver yet.
add_library(handover_virtual_arm STATIC virtual_arm.cpp)
    target_link_libraries(handover_virtual_arm PUBLIC handover_drivers PRIVATE handover_warnings)
        handover_use_precompiled_headers(handover_virtual_arm)
