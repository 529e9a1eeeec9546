# Unit tests of the simulated world (drivers/sim): contact physics, plant, actuators, sensors,
# partners and the scenario files. The reference limit surface in test_sim_contact comes from
# the controller's core, which the simulator itself never calls.
handover_add_gtest(test_sim_contact SOURCES test_sim_contact.cpp LIBS handover_sim handover_core)
handover_add_gtest(test_sim_plant SOURCES test_sim_plant.cpp LIBS handover_sim)
handover_add_gtest(test_sim_devices SOURCES test_sim_devices.cpp LIBS handover_sim)
handover_add_gtest(test_sim_partners SOURCES test_sim_partners.cpp LIBS handover_sim)
handover_add_gtest(test_scenario_file SOURCES test_scenario_file.cpp LIBS handover_app)
