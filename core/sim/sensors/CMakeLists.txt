# ggtwin::sim_sensors: the SR300 depth camera model applied to rendered depth.
ggtwin_sim_library(sensors)
target_link_libraries(ggtwin_sim_sensors PUBLIC ggtwin::core ggtwin::sim_render
                                         PRIVATE Threads::Threads)
# The SR300 model runs over every pixel of every simulated frame: GCC 12 vectorises its
# branch-free passes only from -O3 (at -O2 its cost model refuses loops with epilogues).
# No FP contraction: the AVX-512 clone of its row pass could otherwise fuse multiply-adds
# and its output bits would differ from the baseline's.
set_source_files_properties(src/sr300_model.cc PROPERTIES COMPILE_OPTIONS "-O3;-ffp-contract=off")
