# Fuzz harnesses, one per parser (fuzz_<name>.cc, seed corpus in corpus/<name>/).
# In every build each is linked with replay_main.cc and replays its corpus as a test;
# with -DGGTWIN_FUZZ=ON (the `fuzz` preset, clang) each is also a libFuzzer binary:
#   cmake --preset fuzz && cmake --build --preset fuzz --target fuzz_npy
#   build/fuzz/tests/fuzz/fuzz_npy tests/fuzz/corpus/npy -max_total_time=1800
file(GLOB harnesses CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cc")
foreach(harness ${harnesses})
  get_filename_component(name "${harness}" NAME_WE)
  string(REPLACE "fuzz_" "" parser "${name}")
  add_executable(${name}_replay ${harness} replay_main.cc)
  target_link_libraries(${name}_replay PRIVATE ggtwin::core)
  ggtwin_target_warnings(${name}_replay)
  add_test(NAME fuzz_corpus.${parser}
           COMMAND ${name}_replay "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${parser}")
  if(GGTWIN_FUZZ)
    add_executable(${name} ${harness})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE ggtwin::core)
  endif()
endforeach()
