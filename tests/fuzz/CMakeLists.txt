# Fuzz harnesses, one per parser (fuzz_<name>.cc, seed corpus in corpus/<name>/, a
# dictionary in dict/<name>.dict where one helps). In every build each is linked with
# replay_main.cc and replays its corpus as a test; with -DGGTWIN_FUZZ=ON (the `fuzz`
# preset, clang) each is also a libFuzzer binary:
#   cmake --preset fuzz && cmake --build --preset fuzz
#   build/fuzz/tests/fuzz/fuzz_npy tests/fuzz/corpus/npy -max_total_time=1800
# scripts/fuzz-all.sh runs every harness in turn and writes what each did.

# ggtwin_fuzz_harness(PARSER LIBRARIES...): fuzz_<PARSER>_replay (a test) and, when
# fuzzing, fuzz_<PARSER>.
function(ggtwin_fuzz_harness parser)
  set(name fuzz_${parser})
  add_executable(${name}_replay ${name}.cc replay_main.cc)
  target_link_libraries(${name}_replay PRIVATE ${ARGN})
  ggtwin_target_warnings(${name}_replay)
  add_test(NAME fuzz_corpus.${parser}
           COMMAND ${name}_replay "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${parser}")
  if(GGTWIN_FUZZ)
    add_executable(${name} ${name}.cc)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${name} PRIVATE ${ARGN})
  endif()
endfunction()

ggtwin_fuzz_harness(npy ggtwin::core)
ggtwin_fuzz_harness(scenario ggtwin::core)
ggtwin_fuzz_harness(depth_image ggtwin::core)
ggtwin_fuzz_harness(dataset ggtwin::core)
ggtwin_fuzz_harness(trials_jsonl ggtwin::core)
ggtwin_fuzz_harness(object_manifest ggtwin::sim_assets)
ggtwin_fuzz_harness(mesh ggtwin::sim_assets)
ggtwin_fuzz_harness(urdf ggtwin::sim_robot)
if(TARGET ggcnn_net)
  ggtwin_fuzz_harness(torch_pickle ggcnn_net)
  ggtwin_fuzz_harness(ggcnn_model ggcnn_net)
  find_package(HDF5 REQUIRED COMPONENTS C)
  ggtwin_fuzz_harness(keras_config ggcnn_net ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json)
  foreach(t fuzz_keras_config_replay fuzz_keras_config)
    if(TARGET ${t})
      target_include_directories(${t} SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
    endif()
  endforeach()
endif()
