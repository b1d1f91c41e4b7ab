# libFuzzer targets, one per reader and one for the config parser (scripts/fuzz.sh builds and runs
# them). Built only with ADVOL_BUILD_FUZZERS=ON and clang: libFuzzer is clang's.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ADVOL_BUILD_FUZZERS needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()

# Every library the targets reach is instrumented for coverage and checked by ASan and UBSan; UB
# aborts (no recovery) so that libFuzzer sees it as a crash and keeps the input.
# Debug info comes from the build type (scripts/sanitized_build.sh: -g1, line tables).
set(ADVOL_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
foreach(lib advol_core advol_strategies advol_experiments)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link ${ADVOL_FUZZ_SANITIZERS})
endforeach()

file(GLOB ADVOL_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source ${ADVOL_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${ADVOL_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${ADVOL_FUZZ_SANITIZERS})
  target_link_libraries(${name} PRIVATE advol_experiments)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# The other programs link the instrumented libraries too, so they need the sanitizer runtimes.
foreach(program advol advol_tests)
  if(TARGET ${program})
    target_link_options(${program} PRIVATE ${ADVOL_FUZZ_SANITIZERS})
  endif()
endforeach()
