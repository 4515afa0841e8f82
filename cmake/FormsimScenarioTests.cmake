# formsim_add_scenario_tests(DIRECTORY dir [FORMSIM exe] [PREFIX name] [OUTPUT_DIR dir]
#                            [EXCLUDE regex] [DIGESTS file] [ARGS ...] [LABELS ...])
#
# Registers every *.toml under DIRECTORY (recursively) as a CTest test that runs
# `formsim check FILE` headless: the test fails when the run fails or any of the file's
# [[expect]] entries fails (docs/expectations.md). With DIGESTS, it also fails when the
# run's digest differs from the one pinned in that file (`formsim check --digests`).
# ARGS go to every `formsim check` (e.g. --seeds 1..3, --set key=value). A user's project
# can do the same for its own scenarios after find_package(formsim).
function(formsim_add_scenario_tests)
  cmake_parse_arguments(ARG "" "DIRECTORY;FORMSIM;PREFIX;OUTPUT_DIR;EXCLUDE;DIGESTS" "ARGS;LABELS" ${ARGN})
  if(NOT ARG_DIRECTORY)
    message(FATAL_ERROR "formsim_add_scenario_tests: DIRECTORY is required")
  endif()
  if(NOT ARG_FORMSIM)
    if(TARGET formsim::formsim)
      set(ARG_FORMSIM $<TARGET_FILE:formsim::formsim>)
    elseif(TARGET formsim)
      set(ARG_FORMSIM $<TARGET_FILE:formsim>)
    else()
      message(FATAL_ERROR "formsim_add_scenario_tests: no formsim executable; pass FORMSIM")
    endif()
  endif()
  if(NOT ARG_PREFIX)
    set(ARG_PREFIX "scenario")
  endif()
  if(NOT ARG_OUTPUT_DIR)
    set(ARG_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/scenario-runs")
  endif()
  set(digestArgs "")
  if(ARG_DIGESTS)
    set(digestArgs --digests "${ARG_DIGESTS}")
  endif()
  file(GLOB_RECURSE files CONFIGURE_DEPENDS "${ARG_DIRECTORY}/*.toml")
  list(SORT files)
  foreach(file IN LISTS files)
    file(RELATIVE_PATH relative "${ARG_DIRECTORY}" "${file}")
    if(ARG_EXCLUDE AND relative MATCHES "${ARG_EXCLUDE}")
      continue()
    endif()
    string(REGEX REPLACE "\\.toml$" "" name "${relative}")
    string(REPLACE "/" "-" runDir "${name}")
    add_test(NAME "${ARG_PREFIX}/${name}"
             COMMAND ${ARG_FORMSIM} check "${file}" --jobs 1 --out "${ARG_OUTPUT_DIR}/${runDir}"
                     ${digestArgs} ${ARG_ARGS})
    set_tests_properties("${ARG_PREFIX}/${name}" PROPERTIES LABELS "scenario;${ARG_LABELS}" TIMEOUT 900)
  endforeach()
endfunction()
