# Test objects for the grasp-protocol suite: two easily graspable shapes, so the
# tests exercise the protocols and controllers rather than a detector's skill.
set: blocks
description: "graspable test blocks"
objects:
  - name: block
    mass_kg: 0.08
    friction: 0.9
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.040, 0.050, 0.035]}
  - name: bar
    mass_kg: 0.06
    friction: 0.9
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.030, 0.090, 0.030]}
