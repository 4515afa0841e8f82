# The formsim command: argument parsing and printing, nothing else.
find_package(CLI11 REQUIRED)
add_executable(formsim
  main.cpp
  cli_support.cpp
  run_command.cpp
  validate_command.cpp
  graph_command.cpp
  plot_command.cpp
)
target_link_libraries(formsim PRIVATE formsim_scenarios formsim_faults CLI11::CLI11)
target_compile_definitions(formsim PRIVATE FORMSIM_VERSION="${PROJECT_VERSION}")
if(TARGET formsim_render)
  target_sources(formsim PRIVATE recording.cpp)
  target_link_libraries(formsim PRIVATE formsim_render)
  target_compile_definitions(formsim PRIVATE FORMSIM_HAVE_RENDER=1)
endif()
install(TARGETS formsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
