# Paper Sec. VI-C, "single": the 10 Viereck objects one at a time, 4 attempts per object,
# each after a fresh box-drop placement; closed loop.
# ggtwin run apps/scenarios/viereck_singulated.yaml --out out/viereck_singulated
name: viereck_singulated
seed: 1
protocol:
  kind: static
  object_sets: [viereck]
  trials: 4
  controllers: [closed_loop]
world:
  plugin: sim_world
  placement: none  # the protocol drops the objects of each attempt
camera:
  plugin: sim_camera
  render_robot: false
  model_threads: 1  # one core per attempt
arm:
  plugin: sim_arm
  start_xyz_m: [0.45, -0.062, 0.32]  # camera ~400 mm up; image centre over the workspace centre
gripper: sim_gripper
detector:
  plugin: ggcnn
  threads: 1  # one core per attempt; attempts run in parallel (--threads)
  top_k: 16   # flagged grasps (too wide, a finger on something, the table) go last; the closed loop tracks the first three
controller: closed_loop
