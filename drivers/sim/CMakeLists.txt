# handover_sim: the simulated world — distributed soft contacts, the grasp plant, gripper, arm and
# fingertip-sensor models behind the device ports, human partners, and the world that runs them.
# It must never call the controller's models (core/contact, core/estimation).
add_library(handover_sim STATIC
  contact_patch.cpp
  grasp_plant.cpp
  gripper_model.cpp
  fingertip_sensor_model.cpp
  human_partner.cpp
  sim_world.cpp
)
target_link_libraries(handover_sim PUBLIC handover_drivers handover_virtual_arm PRIVATE handover_warnings)
handover_use_precompiled_headers(handover_sim)
