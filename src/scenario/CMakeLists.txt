add_library(dlmsim_scenario STATIC scenario.cc world.cc grader.cc contact_fidelity.cc slot_grader.cc carry.cc carry_grader.cc)
target_link_libraries(dlmsim_scenario PUBLIC dlmsim_core dlmsim_plant dlmsim_control dlmsim_pilot)
