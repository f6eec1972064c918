# The paper's static household experiment with the pinch gripper on the Mico's flange:
# the shipped scenario with one line changed, the gripper role (and its description,
# which sim_arm mounts on the flange).
name: static_household_pinch
seed: 1
protocol:
  kind: static
  object_sets: [household]
  trials: 10
  controllers: [open_loop, closed_loop]
world:
  plugin: sim_world
  placement: none
camera:
  plugin: sim_camera
  render_robot: false
  model_threads: 1
arm:
  plugin: sim_arm
  start_xyz_m: [0.45, -0.062, 0.32]
gripper: {plugin: pinch_gripper, description: pinch/gripper.yaml}
detector:
  plugin: ggcnn
  threads: 1
  top_k: 16
controller: closed_loop
