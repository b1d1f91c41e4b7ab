# One Catch2 executable; ctest sees every TEST_CASE as its own test.
file(GLOB ADVOL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(advol_tests ${ADVOL_TEST_SOURCES})
target_link_libraries(advol_tests PRIVATE advol_experiments Catch2::Catch2)
# Shared models live beside the repository (../shared/data); ADVOL_SHARED_DATA overrides at run time.
target_compile_definitions(advol_tests PRIVATE
  ADVOL_SHARED_DATA_DEFAULT="${PROJECT_SOURCE_DIR}/../shared/data"
  ADVOL_BINARY="$<TARGET_FILE:advol>"
  ADVOL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(advol_tests advol)
include(Catch)
# --warn NoTests: a test entry whose name filter matches nothing fails instead of passing.
catch_discover_tests(advol_tests EXTRA_ARGS --warn NoTests PROPERTIES TIMEOUT 900)
