# A project outside formsim that uses an installed formsim through find_package: it
# links formsim::scenarios, loads a shipped scenario and runs it (tests/install).
cmake_minimum_required(VERSION 3.25)
project(formsim_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(formsim 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE formsim::scenarios)

# The package's CMake function registers scenario files as tests of this project.
enable_testing()
formsim_add_scenario_tests(DIRECTORY ${FORMSIM_SCENARIO_DIR}/paper PREFIX consumer
                           ARGS --set simulation.duration=1)
