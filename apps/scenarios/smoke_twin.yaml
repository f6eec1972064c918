# One open-loop GG-CNN grasp in the digital twin: Bullet world with one household
# object dropped into the workspace, the simulated SR300 on the Mico's wrist, the
# Mico + KG-2 (sim_arm, sim_gripper), GG-CNN choosing the grasp, the open-loop
# controller of paper Sec. V-E1.
name: smoke_twin
seed: 3
protocol:
  kind: smoke
  max_cycles: 2000
  control_rate_hz: 100
world:
  plugin: sim_world
  object_sets: [household]
  objects: [die]
camera:
  plugin: sim_camera
  # The KG-2's collision boxes fill the upper half of this wrist view (closer than the
  # SR300's 150 mm minimum, so invalid); leave them out until the mount is refined.
  render_robot: false
arm:
  plugin: sim_arm
  start_xyz_m: [0.45, 0.0, 0.30]
gripper:
  plugin: sim_gripper
detector:
  plugin: ggcnn
controller:
  plugin: open_loop
