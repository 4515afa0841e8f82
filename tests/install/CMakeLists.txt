# `cmake --install` into a temporary prefix, then a project outside formsim
# (tests/data/consumer) finds it with find_package(formsim), builds against it, runs a
# shipped scenario through the library, and runs the package's scenario tests.
set(consumerFlags "")
if(FORMSIM_SANITIZE)
  # The installed libraries are instrumented: the consumer must link the runtimes.
  set(consumerFlags "-fsanitize=address,undefined")
endif()
add_test(NAME install/find_package_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/work "${consumerFlags}")
set_tests_properties(install/find_package_consumer PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
