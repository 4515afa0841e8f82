# The Python package formsim: the pure-Python part (formsim/) and the extension
# formsim._core (src/), a pybind11 binding of the library Session. The build assembles
# the package in build/python/formsim, so that `PYTHONPATH=build/python` imports it
# without installing; `cmake --install` copies it into the interpreter's site-packages.
if(NOT formsimPythonAvailable)
  message(FATAL_ERROR "FORMSIM_BUILD_PYTHON is on, but pybind11, NumPy or the headers of "
                      "${FORMSIM_PYTHON_EXECUTABLE} were not found: install pybind11-dev python3-pybind11 "
                      "python3-numpy python3-dev (scripts/install-deps.sh), or configure with "
                      "-DFORMSIM_BUILD_PYTHON=OFF")
endif()
find_package(nlohmann_json 3 REQUIRED)

set(FORMSIM_PYTHON_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/formsim)

# NO_EXTRAS: no link-time optimisation of the module alone (the libraries are not built
# for it) and no stripping: the line tables stay, as in the rest of the build.
pybind11_add_module(formsim_python MODULE NO_EXTRAS
  src/module.cpp
  src/errors.cpp
  src/interruptible.cpp
  src/toml_from_python.cpp
  src/state_arrays.cpp
  src/team_views.cpp
  src/simulation.cpp
  src/simulation_binding.cpp
  src/batch_binding.cpp
)
set_target_properties(formsim_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${FORMSIM_PYTHON_PACKAGE_DIR})
target_link_libraries(formsim_python PRIVATE formsim_scenarios formsim_faults nlohmann_json::nlohmann_json)
if(TARGET formsim_render)
  target_sources(formsim_python PRIVATE src/frame_renderer.cpp)
  target_link_libraries(formsim_python PRIVATE formsim_render)
  target_compile_definitions(formsim_python PRIVATE FORMSIM_PYTHON_HAVE_RENDER=1)
endif()
# formsim.__version__: the project's version, one number for the package and the library.
target_compile_definitions(formsim_python PRIVATE FORMSIM_VERSION="${PROJECT_VERSION}")

# The package's Python files, copied next to the module whenever they change.
set(packageFiles __init__.py _errors.py _results.py _read_run.py _core.pyi py.typed)
set(copied "")
foreach(file IN LISTS packageFiles)
  add_custom_command(OUTPUT ${FORMSIM_PYTHON_PACKAGE_DIR}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/formsim/${file}
                             ${FORMSIM_PYTHON_PACKAGE_DIR}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/formsim/${file})
  list(APPEND copied ${FORMSIM_PYTHON_PACKAGE_DIR}/${file})
endforeach()
add_custom_target(formsim_python_files DEPENDS ${copied})
add_dependencies(formsim_python formsim_python_files)

# Installed into the site-packages that the interpreter searches under the prefix given
# to `cmake --install` (site_dir.py chooses it then, since --prefix may change it), or
# into FORMSIM_PYTHON_INSTALL_DIR under the prefix when that is set.
set(FORMSIM_PYTHON_INSTALL_DIR "" CACHE STRING
    "Where `cmake --install` puts the formsim package, relative to the prefix (empty: the interpreter's site-packages for that prefix)")
install(CODE "
  set(formsimPythonDir \"${FORMSIM_PYTHON_INSTALL_DIR}\")
  if(NOT formsimPythonDir)
    execute_process(COMMAND \"${Python_EXECUTABLE}\" \"${CMAKE_CURRENT_SOURCE_DIR}/site_dir.py\" \"\${CMAKE_INSTALL_PREFIX}\"
                    OUTPUT_VARIABLE formsimPythonDir OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
  endif()
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${formsimPythonDir}\" TYPE DIRECTORY
       FILES \"${FORMSIM_PYTHON_PACKAGE_DIR}\" PATTERN __pycache__ EXCLUDE)
  execute_process(COMMAND \"${Python_EXECUTABLE}\" \"${CMAKE_CURRENT_SOURCE_DIR}/site_dir.py\" --check
                          \"\${CMAKE_INSTALL_PREFIX}/\${formsimPythonDir}\")
" COMPONENT python)
