# Paper Sec. VI-A: static grasping of the household objects, 10 attempts per object, each after a fresh box-drop placement; open and closed loop.
# ggtwin run apps/scenarios/static_household.yaml --out out/static_household [--trials N] [--objects a,b]
name: static_household
seed: 1
protocol:
  kind: static
  object_sets: [household]
  trials: 10
  controllers: [open_loop, closed_loop]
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
