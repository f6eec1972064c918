# The pinch gripper's spec: what its datasheet says, checked by `ggtwin gripper check`.
name: pinch
urdf: pinch.urdf
tool_link: pinch_tool
fingers:
  joints: [pinch_left_slide, pinch_right_slide]
  pads: [pinch_left_finger, pinch_right_finger]
  pad: {finger_thickness_m: 0.01, finger_width_m: 0.018, finger_length_m: 0.05,
        tip_below_tool_m: 0.01}
datasheet:
  stroke_m: 0.06
  grip_force_n: [5, 30]
  speed_mps: [0.01, 0.06]
  pad_friction: 1.0
grip_force_n: 20
sources:
  - "a made-up hand for the out-of-tree walk: 60 mm stroke, 30 N, 30 mm/s per finger"
