# advol_strategies: implementations of the core interfaces, and the registry that builds them by
# name from JSON. The only place OpenVDB and Embree are included.
file(GLOB_RECURSE ADVOL_STRATEGY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(advol_strategies STATIC ${ADVOL_STRATEGY_SOURCES})
target_link_libraries(advol_strategies PUBLIC advol_core PRIVATE OpenVDB::openvdb embree)
