# Procedural models: the bundled examples and the tests' fixture builders. Deterministic:
# the same build always writes byte-identical files.
file(GLOB SYMHEX_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/*.cpp)
add_library(symhex_models STATIC ${SYMHEX_MODEL_SOURCES})
target_include_directories(symhex_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(symhex_models PUBLIC symhex PRIVATE CGAL::CGAL)

add_executable(symhex_make_examples generator/make_examples.cpp)
set_target_properties(symhex_make_examples PROPERTIES OUTPUT_NAME symhex-make-examples
                      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(symhex_make_examples PRIVATE symhex_models)

# The bundled examples, written into <build>/examples at build time.
set(SYMHEX_EXAMPLES_DIR ${CMAKE_BINARY_DIR}/examples)
add_custom_command(OUTPUT ${SYMHEX_EXAMPLES_DIR}/.stamp
  COMMAND symhex_make_examples ${SYMHEX_EXAMPLES_DIR}
  COMMAND ${CMAKE_COMMAND} -E touch ${SYMHEX_EXAMPLES_DIR}/.stamp
  DEPENDS symhex_make_examples
  COMMENT "Generating the bundled examples")
add_custom_target(symhex_examples ALL DEPENDS ${SYMHEX_EXAMPLES_DIR}/.stamp)

# Every program in examples/ runs under CTest.
if(BUILD_TESTING)
  add_test(NAME "examples: symhex-make-examples writes the bundled examples"
           COMMAND symhex_make_examples ${CMAKE_CURRENT_BINARY_DIR}/examples_test_output)
  set_tests_properties("examples: symhex-make-examples writes the bundled examples" PROPERTIES LABELS examples)
endif()
