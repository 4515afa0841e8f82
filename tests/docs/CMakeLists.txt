# The pages match the code (docs_examples.sh: every ```toml and ```sh block of README.md
# and docs/*.md) and the project stands alone (self_contained.sh).
add_test(NAME docs/self_contained COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/self_contained.sh ${PROJECT_SOURCE_DIR})

if(FORMSIM_BUILD_APP)
  add_executable(toml_fragment_check toml_fragment_check.cpp)
  target_link_libraries(toml_fragment_check PRIVATE tomlplusplus::tomlplusplus)
  add_test(NAME docs/examples
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_examples.sh $<TARGET_FILE:formsim>
                   $<TARGET_FILE:toml_fragment_check> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/examples-work)
  set_tests_properties(docs/examples PROPERTIES TIMEOUT 900)
  # ```python blocks run on the module of this build (docs_examples.sh).
  if(TARGET formsim_python)
    set_property(TEST docs/examples PROPERTY ENVIRONMENT
                 FORMSIM_PYTHON=${Python_EXECUTABLE} PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
                 MPLBACKEND=Agg)
  endif()
endif()

# docs/schemes.md's comparison table is what scripts/compare_schemes.py's runs give.
if(FORMSIM_BUILD_APP)
  find_program(FORMSIM_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  add_test(NAME docs/schemes_table
           COMMAND ${FORMSIM_DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/compare_schemes.py $<TARGET_FILE:formsim>
                   --check --no-figure)
  set_tests_properties(docs/schemes_table PROPERTIES TIMEOUT 600)
endif()
