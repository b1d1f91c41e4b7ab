# advol_core: meshes, geometry, predicates, operators, I/O, metrics and the advancing loop.
# No OpenVDB or Embree here: core reaches them only through core/interfaces.
file(GLOB_RECURSE ADVOL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(advol_core STATIC ${ADVOL_CORE_SOURCES})
target_include_directories(advol_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(advol_core PUBLIC Eigen3::Eigen TBB::tbb nlohmann_json::nlohmann_json Threads::Threads
                                 PRIVATE CGAL::CGAL)
target_compile_definitions(advol_core PUBLIC ADVOL_VERSION="${PROJECT_VERSION}")
