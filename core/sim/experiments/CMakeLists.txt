# ggtwin::sim_experiments: the grasp-experiment protocols (src/PROTOCOLS.md), their random
# draws (grasp_experiment), trial summaries (grasp_summary, JSON), the grip watch and the
# failed attempts' evidence (attempt_evidence) with their 3-D replay (attempt_replay),
# whose meshes a run stores once (evidence_meshes), and the detector's frames kept small
# (decision_frames, the twin's and a real run's).
ggtwin_sim_library(experiments)
# The FCL approach check takes the vertical tool pose of datagen (grasp_candidates.h).
target_link_libraries(ggtwin_sim_experiments
  PUBLIC ggtwin::core ggtwin::sim_physics nlohmann_json::nlohmann_json
  PRIVATE ggtwin::sim_assets ggtwin::sim_collision ggtwin::sim_datagen ggtwin::sim_render
          Threads::Threads)
