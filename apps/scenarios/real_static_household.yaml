# static_household.yaml on the real robot through the vendor SDKs: the same protocol,
# object set, attempts, controllers and detector; camera, arm and gripper are the
# hardware's and there is no world. The operator places each object and confirms
# before the arm moves; the gripper's width after the lift says whether it holds
# something, and `--operator` asks what happened (or `ggtwin label DIR` afterwards).
# The records pair with the twin's run of the same seed: ggtwin compare TWIN REAL.
# ggtwin run apps/scenarios/real_static_household.yaml --out out/real_household --operator [--objects mug,die] [--trials N]
name: real_static_household
seed: 1
protocol:
  kind: static
  object_sets: [household]
  trials: 10
  controllers: [open_loop, closed_loop]
  max_attempt_s: 60           # wall clock: the arm is slower than in the twin
safety:
  max_linear_mps: 0.10
  max_angular_radps: 0.8
  # The Mico's base frame: a box above the table, clear of the base and the mount.
  workspace_min_m: [-0.45, -0.60, 0.03]
  workspace_max_m: [0.45, -0.15, 0.55]
camera:
  plugin: realsense_camera
  library: librealsense2.so.2
  width: 640
  height: 480
  fps: 30
arm:
  plugin: kinova_arm
  library: Kinova.API.USBCommandLayerUbuntu.so
  armed: false                 # set true to let the arm move
  max_linear_mps: 0.10
gripper:
  plugin: kinova_gripper
  library: Kinova.API.USBCommandLayerUbuntu.so
  max_width_m: 0.07
detector:
  plugin: ggcnn
  top_k: 16
controller: closed_loop
