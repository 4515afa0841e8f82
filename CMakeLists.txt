cmake_minimum_required(VERSION 3.25)
project(formsim VERSION 0.1.0 DESCRIPTION "Multi-robot formation control under faults, on Box2D"
        LANGUAGES CXX)

# Options only here, all prefixed FORMSIM_. Tests, benchmarks and the command line are
# built only when formsim is the top-level project, so embedding it costs nothing extra.
option(FORMSIM_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(FORMSIM_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(FORMSIM_BUILD_APP "Build the formsim command" ${PROJECT_IS_TOP_LEVEL})
option(FORMSIM_BUILD_RENDER "Build the OSMesa renderer" ON)
option(FORMSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FORMSIM_FUZZ "Build the libFuzzer targets in fuzz/ (clang; instruments every library built)" OFF)
option(FORMSIM_QUIET_BOX2D_TIMERS
       "Replace Box2D's profiling timers (gettimeofday per island) with no-ops" ON)
# The Python package (python/, docs/python.md): on when Debian's pybind11 is found. Not in
# sanitizer or fuzz builds: ASan inside a Python extension needs its runtime preloaded.
include(cmake/FormsimPython.cmake)
set(formsimPythonDefault ${formsimPythonAvailable})
if(FORMSIM_SANITIZE OR FORMSIM_FUZZ)
  set(formsimPythonDefault OFF)
endif()
option(FORMSIM_BUILD_PYTHON "Build the Python module formsim (needs pybind11 and NumPy)" ${formsimPythonDefault})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# Internal invariants are asserts that stay on in RelWithDebInfo.
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")
string(REPLACE "-O2" "-O3" CMAKE_CXX_FLAGS_RELWITHDEBINFO "${CMAKE_CXX_FLAGS_RELWITHDEBINFO}")

if(FORMSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(FORMSIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)
# No multiply-add is fused, whatever instructions the target has: the same bits on every
# processor and with any -march (the drive train picks its vector width at run time).
add_compile_options(-ffp-contract=off)
# GCC 12 reports -Wrestrict, -Warray-bounds and -Wstringop-overflow falsely inside
# std::string when it inlines its copies at -O2 and above (GCC bugs 105329 and 105651, fixed
# in GCC 13): the warnings point into the library's headers, not at this code. Real
# out-of-bounds accesses are what the AddressSanitizer pass of the suite is for.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict -Wno-array-bounds -Wno-stringop-overflow)
endif()

find_package(box2d 2.4 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(Threads REQUIRED)
# The robot stack's threads (simulation.threads): Debian's oneTBB.
find_package(TBB REQUIRED)

include(GNUInstallDirs)

add_subdirectory(engine)
add_subdirectory(faults)
add_subdirectory(scenarios)
if(FORMSIM_BUILD_RENDER)
  add_subdirectory(render)
endif()
if(FORMSIM_BUILD_APP)
  add_subdirectory(app)
endif()
if(FORMSIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(FORMSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FORMSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FORMSIM_FUZZ)
  add_subdirectory(fuzz)
endif()

# Installation: the libraries and their public headers, the formsim command (app/), the
# shipped scenarios, and a CMake package: find_package(formsim) gives formsim::engine,
# formsim::faults, formsim::scenarios (formsim::render when built), formsim::formsim and
# formsim_add_scenario_tests. tests/install builds a project against it.
include(CMakePackageConfigHelpers)
set(FORMSIM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/formsim)
set(formsimModules engine faults scenarios)
if(TARGET formsim_render)
  list(APPEND formsimModules render)
endif()
foreach(module IN LISTS formsimModules)
  install(TARGETS formsim_${module} EXPORT formsimTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
install(EXPORT formsimTargets NAMESPACE formsim:: DESTINATION ${FORMSIM_INSTALL_CMAKEDIR})
set(FORMSIM_PACKAGE_HAS_RENDER OFF)
if(TARGET formsim_render)
  set(FORMSIM_PACKAGE_HAS_RENDER ON)
endif()
configure_package_config_file(cmake/formsimConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/formsimConfig.cmake
                              INSTALL_DESTINATION ${FORMSIM_INSTALL_CMAKEDIR} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/formsimConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/formsimConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/formsimConfigVersion.cmake
              cmake/FormsimScenarioTests.cmake
        DESTINATION ${FORMSIM_INSTALL_CMAKEDIR})
# The scenario library (paper/, faults/, examples/, sweeps/), without the module's code.
install(DIRECTORY scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/formsim/scenarios
        FILES_MATCHING PATTERN "*.toml"
        PATTERN "include" EXCLUDE PATTERN "src" EXCLUDE)
