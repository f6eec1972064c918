# Clutter set (paper Sec. VI-C): stand-ins for the 10 objects of Viereck et al. (2017),
# which the paper recreated "as closely as possible" and shows only in a figure; the
# names below describe the project's procedural stand-ins (toy-like household items).
set: viereck
description: "10 stand-ins for the Viereck et al. 2017 clutter objects (GG-CNN Sec. VI-C)"
objects:
  - name: foam_block
    mass_kg: 0.02
    friction: 1.0
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.060, 0.040, 0.030]}
  - name: toy_car
    mass_kg: 0.05
    friction: 0.8
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.070, 0.030, 0.018]}
        xyz_m: [0, 0, 0.015]
      - box: {size_m: [0.035, 0.028, 0.015]}
        xyz_m: [-0.005, 0, 0.031]
      - cylinder: {radius_m: 0.009, height_m: 0.034}
        xyz_m: [0.022, 0, 0.009]
        rpy_rad: [1.5708, 0, 0]
      - cylinder: {radius_m: 0.009, height_m: 0.034}
        xyz_m: [-0.022, 0, 0.009]
        rpy_rad: [1.5708, 0, 0]
  - name: plastic_bottle
    mass_kg: 0.04
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - cylinder: {radius_m: 0.030, height_m: 0.140}
        rpy_rad: [0, 1.5708, 0]
      - cylinder: {radius_m: 0.013, height_m: 0.030}
        xyz_m: [0.085, 0, 0]
        rpy_rad: [0, 1.5708, 0]
  - name: can
    mass_kg: 0.10
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - cylinder: {radius_m: 0.033, height_m: 0.100}
  - name: sponge
    mass_kg: 0.01
    friction: 1.0
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.090, 0.060, 0.025]}
  - name: tape_measure
    mass_kg: 0.12
    friction: 0.8
    scale: 1.0
    no_depth_return: false
    parts:
      - cylinder: {radius_m: 0.032, height_m: 0.030}
        xyz_m: [0, 0, 0.015]
      - box: {size_m: [0.030, 0.060, 0.030]}
        xyz_m: [-0.018, 0, 0.015]
  - name: brush
    mass_kg: 0.05
    friction: 0.8
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.120, 0.020, 0.015]}
      - box: {size_m: [0.050, 0.040, 0.030]}
        xyz_m: [0.080, 0, 0.005]
  - name: toy_ring
    mass_kg: 0.03
    friction: 0.8
    scale: 1.0
    no_depth_return: false
    parts:
      - ring: {inner_radius_m: 0.020, outer_radius_m: 0.035, height_m: 0.015, segments: 12}
  - name: plastic_cup
    mass_kg: 0.02
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - ring: {inner_radius_m: 0.033, outer_radius_m: 0.036, height_m: 0.080, segments: 12}
        xyz_m: [0, 0, 0.040]
      - cylinder: {radius_m: 0.033, height_m: 0.004}
        xyz_m: [0, 0, 0.002]
  - name: banana
    mass_kg: 0.12
    friction: 0.8
    scale: 1.0
    no_depth_return: false
    parts:
      - chain:
          radius_m: 0.017
          points_m: [[-0.080, 0.020, 0], [-0.040, -0.005, 0], [0.000, -0.012, 0], [0.040, -0.005, 0],
                     [0.080, 0.020, 0]]
