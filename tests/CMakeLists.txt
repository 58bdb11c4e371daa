# One Catch2 executable per stage folder (tests/<stage>/*.cpp -> test_<stage>), tags per
# stage, [slow] for long cases. A missing ../shared/data fixture fails loudly unless
# SYMHEX_SHARED_DATA is set to an empty string.
set(SYMHEX_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Real models written by others")

add_library(symhex_catch_main STATIC support/catch_main.cpp)
target_link_libraries(symhex_catch_main PUBLIC Catch2::Catch2)

file(GLOB SYMHEX_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
list(REMOVE_ITEM SYMHEX_TEST_SUPPORT ${CMAKE_CURRENT_SOURCE_DIR}/support/catch_main.cpp)
add_library(symhex_test_support STATIC ${SYMHEX_TEST_SUPPORT})
target_include_directories(symhex_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/libsymhex/src)
target_link_libraries(symhex_test_support PUBLIC symhex symhex_models Catch2::Catch2)
target_compile_definitions(symhex_test_support PUBLIC
  SYMHEX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SYMHEX_BINARY_DIR="${PROJECT_BINARY_DIR}"
  SYMHEX_SHARED_DATA_DIR="${SYMHEX_SHARED_DATA}"
  SYMHEX_CLI="$<TARGET_FILE:symhex_cli>"
  SYMHEX_SYSTEM_PYTHON="/usr/bin/python3")
add_dependencies(symhex_test_support symhex_cli symhex_examples)

include(Catch)
file(GLOB SYMHEX_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${SYMHEX_TEST_DIRS})
  get_filename_component(stage ${dir} NAME)
  if(NOT IS_DIRECTORY ${dir} OR stage STREQUAL "support" OR stage STREQUAL "data" OR stage STREQUAL "package")
    continue()
  endif()
  file(GLOB stage_sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT stage_sources)
    continue()
  endif()
  add_executable(test_${stage} ${stage_sources})
  target_link_libraries(test_${stage} PRIVATE symhex_catch_main symhex_test_support CGAL::CGAL Eigen3::Eigen
                        nlohmann_json::nlohmann_json TBB::tbb)
  # -w NoTests: a ctest entry whose name no longer selects its Catch test fails (a test name
  # with a ";" used to be cut by CMake and run nothing).
  catch_discover_tests(test_${stage} TEST_PREFIX "${stage}: " WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       EXTRA_ARGS -w NoTests
                       PROPERTIES LABELS ${stage})
endforeach()

# The packaging test: install into a temporary prefix, then configure, build and run a
# consumer that only does find_package(symhex).
add_test(NAME "package: find_package(symhex) consumer"
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/package_test -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_package_test.cmake)
set_tests_properties("package: find_package(symhex) consumer" PROPERTIES LABELS package)
