# formsim::faults — fault models as data, and the scheduler that applies them at the seams.
add_library(formsim_faults INTERFACE)
add_library(formsim::faults ALIAS formsim_faults)
target_link_libraries(formsim_faults INTERFACE formsim_engine)
