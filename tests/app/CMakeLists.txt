# Whole-program tests: every shipped scenario runs headless, the command line's contract
# (exit codes, messages, atomic outputs), determinism and the paper's reported results.
include(${PROJECT_SOURCE_DIR}/cmake/FormsimScenarioTests.cmake)
formsim_add_scenario_tests(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios EXCLUDE "^sweeps/")

add_test(NAME app/command_line
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/command_line_test.sh $<TARGET_FILE:formsim>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli-work)
set_tests_properties(app/command_line PROPERTIES TIMEOUT 300)

find_package(nlohmann_json REQUIRED)
formsim_add_test_binary(formsim_app_tests
  SOURCES
    paper_cases_test.cpp
    run_outputs_test.cpp
  LIBS formsim_scenarios nlohmann_json::nlohmann_json)
