# advol_experiments: configs, runs, sweeps, metrics, tables and reports; and the advol tool itself.
file(GLOB_RECURSE ADVOL_EXPERIMENT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ADVOL_EXPERIMENT_SOURCES EXCLUDE REGEX ".*/cli/main\\.cpp$")
add_library(advol_experiments STATIC ${ADVOL_EXPERIMENT_SOURCES})
target_link_libraries(advol_experiments PUBLIC advol_strategies)

# configs/default.json is compiled in: `advol mesh` without --config runs it. CMake re-runs when it changes.
set(ADVOL_DEFAULT_CONFIG_FILE ${PROJECT_SOURCE_DIR}/configs/default.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ADVOL_DEFAULT_CONFIG_FILE})
file(READ ${ADVOL_DEFAULT_CONFIG_FILE} ADVOL_DEFAULT_CONFIG_TEXT)
configure_file(config/default_config.inc.in ${CMAKE_CURRENT_BINARY_DIR}/generated/default_config.inc @ONLY)
target_include_directories(advol_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(advol cli/main.cpp)
target_link_libraries(advol PRIVATE advol_experiments)
# The tool lives at build/advol, whatever the build layout.
set_target_properties(advol PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
