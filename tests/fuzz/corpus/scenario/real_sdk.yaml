# The smoke_twin attempt on the real robot through the vendor SDKs: the SR300 over
# librealsense2 and the Mico + KG-2 over the Kinova USB API (both loaded at run time).
# Compared with smoke_twin.yaml only the plugin lines of camera, arm and gripper differ
# (and there is no world: time is the wall clock).
#
# Motion needs two deliberate steps: `armed: true` under arm (the plugin sends only
# zero velocity otherwise) and `safety.armed` left true. Run first with arm.armed false
# to check the camera, detections and tool pose with the arm held still.
name: real_sdk
seed: 3
protocol:
  kind: smoke
  max_cycles: 3000
  control_rate_hz: 100
safety:
  max_linear_mps: 0.10        # slower than the twin while the rig is new
  max_angular_radps: 0.8
  # The Mico's base frame: a box above the table, clear of the base and the mount.
  workspace_min_m: [-0.45, -0.60, 0.03]
  workspace_max_m: [0.45, -0.15, 0.55]
camera:
  plugin: realsense_camera
  library: librealsense2.so.2  # or a full path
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
controller:
  plugin: open_loop
