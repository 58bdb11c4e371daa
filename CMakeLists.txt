cmake_minimum_required(VERSION 3.20)
project(symhex VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(SYMHEX_CCACHE ccache)
if(SYMHEX_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${SYMHEX_CCACHE})
endif()

option(SYMHEX_WITH_TETGEN "Build the TetGen baseline (AGPL-3.0 TetGen is linked only when ON)" ON)
option(SYMHEX_BUILD_TESTS "Build the test suite" ON)
option(SYMHEX_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(BUILD_SHARED_LIBS "Build libsymhex as a shared library" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Trap: CGAL switches testing off, so CTest must be included before it.
if(SYMHEX_BUILD_TESTS)
  include(CTest)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(TBB REQUIRED)
if(SYMHEX_WITH_TETGEN)
  find_package(TetGen REQUIRED)
endif()

add_subdirectory(libsymhex)
add_subdirectory(tools)
add_subdirectory(examples)
if(SYMHEX_BUILD_TESTS AND BUILD_TESTING)
  find_package(Catch2 2.13 REQUIRED)
  add_subdirectory(tests)
endif()
if(SYMHEX_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

include(CMakePackageConfigHelpers)
include(GNUInstallDirs)
configure_package_config_file(cmake/symhexConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/symhexConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/symhex)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/symhexConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/symhexConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/symhexConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/symhex)
