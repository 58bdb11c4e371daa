# One library, one folder per stage (DESIGN.md §3). Sources are globbed per stage so a
# new file is picked up by re-running CMake; heavy CGAL headers stay in a few TUs.
file(GLOB_RECURSE SYMHEX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE SYMHEX_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/symhex/*.h)

add_library(symhex ${SYMHEX_SOURCES} ${SYMHEX_HEADERS})
add_library(symhex::symhex ALIAS symhex)
target_include_directories(symhex
  PUBLIC  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
          $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(symhex PRIVATE CGAL::CGAL Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb)
# zlib: reading compressed VTU (meshio writes vtkZLibDataCompressor by default).
find_package(ZLIB REQUIRED)
target_link_libraries(symhex PRIVATE ZLIB::ZLIB)
# GLPK: the integer program of interval assignment (quadmesh).
find_library(SYMHEX_GLPK_LIBRARY glpk REQUIRED)
target_link_libraries(symhex PRIVATE ${SYMHEX_GLPK_LIBRARY})
if(SYMHEX_WITH_TETGEN)
  target_link_libraries(symhex PRIVATE TetGen::TetGen)
  target_compile_definitions(symhex PUBLIC SYMHEX_WITH_TETGEN=1)
endif()
target_compile_options(symhex PRIVATE -Wall -Wextra -Wno-unused-parameter)
set_target_properties(symhex PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

include(GNUInstallDirs)
install(TARGETS symhex EXPORT symhexTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/symhex DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT symhexTargets NAMESPACE symhex:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/symhex)
