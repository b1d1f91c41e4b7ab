# advol_experiments: configs, runs, sweeps, metrics, tables and reports; and the advol tool itself.
file(GLOB_RECURSE ADVOL_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ADVOL_EXPERIMENT_SOURCES EXCLUDE REGEX ".*/cli/main\\.cpp$")
add_library(advol_experiments STATIC ${ADVOL_EXPERIMENT_SOURCES})
target_link_libraries(advol_experiments PUBLIC advol_strategies)

add_executable(advol cli/main.cpp)
target_link_libraries(advol PRIVATE advol_experiments)
# The tool lives at build/advol, whatever the build layout.
set_target_properties(advol PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
