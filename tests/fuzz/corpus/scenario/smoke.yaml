# Smoke scenario: one plugin of each role, one open-loop attempt on recorded depth,
# with GG-CNN choosing the grasp.
# The depth comes from the Jacquard samples in the shared data folder (set
# GGTWIN_SHARED_DATA to move it). Jacquard does not publish its virtual camera, so the
# intrinsics below are this file's assumption (a 1024 px image over a ~60 deg view),
# and the arm starts so the camera sits ~1.57 m above the table, where Jacquard's was.
name: smoke
seed: 1
protocol:
  kind: smoke
  max_cycles: 4000
  control_rate_hz: 100
world:
  plugin: kinematic_world
  step_s: 0.001
camera:
  plugin: file_camera
  folder: ${GGTWIN_SHARED_DATA}/jacquard_samples/1a9fa4c269cfcc1b738e43095496b061
  suffix: _perfect_depth.tiff
  rate_hz: 30
  fx: 886.8
  fy: 886.8
  cx: 511.5
  cy: 511.5
arm:
  plugin: kinematic_arm
  start_xyz_m: [0.0, 0.0, 1.50]
  max_linear_mps: 0.25
gripper:
  plugin: kinematic_gripper
  max_width_m: 0.07
detector:
  plugin: ggcnn          # official Cornell weights from the shared data folder
  crop_px: 1024          # Jacquard views are 1024 px square: use all of it
controller:
  plugin: open_loop
  pregrasp_height_m: 0.17
  max_linear_mps: 0.25
