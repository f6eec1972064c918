# The smoke_twin attempt on the real robot through ROS1: depth from realsense2_camera
# (its default topics) and the Mico + KG-2 through the kinova-ros driver
# (`roslaunch kinova_bringup kinova_robot.launch kinova_robotType:=m1n6s200`).
# Compared with smoke_twin.yaml only the plugin lines of camera, arm and gripper differ.
# ROS_MASTER_URI (and ROS_IP) must be set in ggtwin's environment.
#
# Motion needs `armed: true` under arm (zero velocity is sent otherwise).
name: real_ros
seed: 3
protocol:
  kind: smoke
  max_cycles: 3000
  control_rate_hz: 100
safety:
  max_linear_mps: 0.10
  max_angular_radps: 0.8
  workspace_min_m: [-0.45, -0.60, 0.03]
  workspace_max_m: [0.45, -0.15, 0.55]
camera:
  plugin: ros_camera
  depth_topic: /camera/depth/image_rect_raw   # 16UC1 mm or 32FC1 m
  info_topic: /camera/depth/camera_info
arm:
  plugin: ros_arm
  robot: m1n6s200              # topics /m1n6s200_driver/in/cartesian_velocity, out/tool_pose,
                               # out/tool_wrench (the tool force; finger contact without it)
  armed: false                 # set true to let the arm move
  max_linear_mps: 0.10
gripper:
  plugin: ros_gripper
  robot: m1n6s200
  max_width_m: 0.07
detector:
  plugin: ggcnn
controller:
  plugin: open_loop
