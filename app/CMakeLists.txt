# The formsim command: argument parsing and printing, nothing else.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(formsim
  main.cpp
  cli_support.cpp
  run_command.cpp
  progress_line.cpp
  run_report.cpp
  run_budget.cpp
  validate_command.cpp
  sweep_file.cpp
  graph_command.cpp
  plot_command.cpp
)
# nlohmann_json: `formsim run` reads the fault lines it prints back from summary.json.
target_link_libraries(formsim PRIVATE formsim_scenarios formsim_faults CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(formsim PRIVATE FORMSIM_VERSION="${PROJECT_VERSION}")
if(TARGET formsim_render)
  target_sources(formsim PRIVATE recording.cpp)
  target_link_libraries(formsim PRIVATE formsim_render)
  target_compile_definitions(formsim PRIVATE FORMSIM_HAVE_RENDER=1)
  # formsim play, when GLFW and Dear ImGui are found (app/play/CMakeLists.txt).
  add_subdirectory(play)
  if(TARGET formsim_play_window)
    target_sources(formsim PRIVATE play/play_command.cpp)
    target_link_libraries(formsim PRIVATE formsim_play_window)
    target_compile_definitions(formsim PRIVATE FORMSIM_HAVE_PLAY=1)
  endif()
endif()

# formsim check and formsim sweep (docs/expectations.md, docs/sweeps.md). The sweep's
# robustness map is drawn by the renderer when it is built (robustness_map.cpp).
target_sources(formsim PRIVATE
  check_command.cpp
  check_rows.cpp
  seed_statistics.cpp
  sweep_command.cpp
  expectation_report.cpp
  junit_report.cpp
  pinned_digests.cpp
  sweep_report.cpp
  robustness_map.cpp
)
set_source_files_properties(pinned_digests.cpp PROPERTIES COMPILE_DEFINITIONS FORMSIM_BOX2D_VERSION="${box2d_VERSION}")
if(NOT TARGET formsim_render)
  message(STATUS "formsim: no renderer: `formsim sweep` will skip its robustness map")
endif()

set_target_properties(formsim PROPERTIES EXPORT_NAME formsim)
install(TARGETS formsim EXPORT formsimTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
