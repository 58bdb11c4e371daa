# Each benchmarks/*.cpp is one program printing machine-readable rows (CSV on stdout).
file(GLOB SYMHEX_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${SYMHEX_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/libsymhex/src)
  target_link_libraries(${name} PRIVATE symhex symhex_models CGAL::CGAL Eigen3::Eigen TBB::tbb)
endforeach()
