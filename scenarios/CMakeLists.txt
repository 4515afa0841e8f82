# formsim::scenarios — TOML -> definition structs, and running them with outputs.
add_library(formsim_scenarios STATIC
  src/diagnostics.cpp
  src/diagnostic_sink.cpp
  src/suggestions.cpp
  src/toml_reader.cpp
  src/table_reader.cpp
  src/overrides.cpp
  src/formation_shapes.cpp
  src/topology.cpp
  src/scenario_def.cpp
  src/read_simulation.cpp
  src/read_safety.cpp
  src/read_world.cpp
  src/read_execution.cpp
  src/profile_include.cpp
  src/read_trajectory.cpp
  src/read_robot_types.cpp
  src/read_formation.cpp
  src/read_team.cpp
  src/read_graphs.cpp
  src/read_scheme.cpp
  src/loader.cpp
  src/interrupt.cpp
  src/input_file.cpp
  src/toml_parse.cpp
)
add_library(formsim::scenarios ALIAS formsim_scenarios)
set_target_properties(formsim_scenarios PROPERTIES EXPORT_NAME scenarios POSITION_INDEPENDENT_CODE ON)
target_include_directories(formsim_scenarios PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# toml++ is public: overrides.hpp applies `--set` to a parsed toml::table.
target_link_libraries(formsim_scenarios PUBLIC formsim_engine formsim_faults tomlplusplus::tomlplusplus)

# Running a scenario and writing its outputs (summary.json, timeseries.csv, events.jsonl).
find_package(nlohmann_json 3 REQUIRED)
target_sources(formsim_scenarios PRIVATE
  src/run_outputs.cpp
  src/run_files.cpp
  src/csv.cpp
  src/output_files.cpp
  src/output_targets.cpp
  src/summary.cpp
  src/summary_contacts.cpp
  src/runner.cpp
  src/fault_writer.cpp
  src/session.cpp
  src/session_live.cpp
)
target_link_libraries(formsim_scenarios PRIVATE nlohmann_json::nlohmann_json)

# [[faults]] and [recovery].
target_sources(formsim_scenarios PRIVATE src/read_faults.cpp src/read_fault_entry.cpp src/read_fault_fields.cpp)

# [render]
target_sources(formsim_scenarios PRIVATE src/read_render.cpp)

# [[expect]] (docs/expectations.md), parallel runs for `formsim check`, and sweeps.
target_sources(formsim_scenarios PRIVATE
  src/expectation.cpp
  src/expectation_text.cpp
  src/read_expectations.cpp
  src/parallel_runs.cpp
  src/sweep_def.cpp
  src/sweep_points.cpp
  src/sweep_results.cpp
  src/sweep_cells.cpp
  src/sweep_folder.cpp
  src/sweep_runner.cpp
)
target_link_libraries(formsim_scenarios PUBLIC Threads::Threads)
# A sweep's identity holds the versions that ran it: results of other versions are not resumed.
set_source_files_properties(src/sweep_folder.cpp PROPERTIES COMPILE_DEFINITIONS
  "FORMSIM_VERSION=\"${PROJECT_VERSION}\";FORMSIM_BOX2D_VERSION=\"${box2d_VERSION}\"")
