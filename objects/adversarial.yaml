# Adversarial set (paper Sec. V-B): the 8 3D-printed objects of Dex-Net 2.0 (Mahler et
# al. 2017). These are the project's own non-convex procedural stand-ins of similar
# size and mass (PLA prints, 30-100 g), with the inclined and curved faces and the
# protrusions that make the originals hard to grasp. The real meshes (where present)
# join through objects/shared_meshes.yaml. The last two names are stand-ins for the
# remaining Dex-Net objects.
set: adversarial
description: "8 non-convex stand-ins for the Dex-Net 2.0 adversarial objects (GG-CNN Sec. V-B)"
objects:
  - name: bar_clamp
    mass_kg: 0.06
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.120, 0.012, 0.012]}
      - box: {size_m: [0.012, 0.050, 0.014]}
        xyz_m: [0.054, 0.019, 0]
      - box: {size_m: [0.012, 0.040, 0.014]}
        xyz_m: [-0.020, 0.014, 0]
        rpy_rad: [0, 0, 0.25]
      - hull: {points_m: [[-0.060, -0.006, -0.006], [-0.060, -0.006, 0.006], [-0.040, -0.006, -0.006],
                          [-0.040, -0.006, 0.006], [-0.055, -0.030, -0.004], [-0.055, -0.030, 0.004],
                          [-0.045, -0.030, -0.004], [-0.045, -0.030, 0.004]]}
  - name: gearbox
    mass_kg: 0.09
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.050, 0.040, 0.030]}
        xyz_m: [0, 0, 0.015]
      - cylinder: {radius_m: 0.012, height_m: 0.030}
        xyz_m: [0.030, 0, 0.015]
        rpy_rad: [0, 1.5708, 0]
      - cylinder: {radius_m: 0.008, height_m: 0.020}
        xyz_m: [-0.010, 0.010, 0.040]
      - hull: {points_m: [[-0.025, -0.020, 0.030], [0.025, -0.020, 0.030], [-0.025, -0.005, 0.030],
                          [0.025, -0.005, 0.030], [-0.025, -0.020, 0.045], [0.010, -0.020, 0.045]]}
  - name: nozzle
    mass_kg: 0.04
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - ring: {inner_radius_m: 0.012, outer_radius_m: 0.028, height_m: 0.008, segments: 8}
        xyz_m: [0, 0, 0.004]
      - cylinder: {radius_m: 0.014, height_m: 0.030}
        xyz_m: [0, 0, 0.023]
      - hull: {points_m: [[0.014, 0, 0.038], [-0.014, 0, 0.038], [0, 0.014, 0.038], [0, -0.014, 0.038],
                          [0.005, 0, 0.070], [-0.005, 0, 0.070], [0, 0.005, 0.070], [0, -0.005, 0.070]]}
  - name: part1
    mass_kg: 0.05
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.070, 0.030, 0.008]}
        xyz_m: [0, 0, 0.004]
      - hull: {points_m: [[0.027, -0.015, 0.008], [0.035, -0.015, 0.008], [0.027, 0.015, 0.008],
                          [0.035, 0.015, 0.008], [0.010, -0.015, 0.045], [0.018, -0.015, 0.045],
                          [0.010, 0.015, 0.045], [0.018, 0.015, 0.045]]}
      - ring: {inner_radius_m: 0.006, outer_radius_m: 0.012, height_m: 0.008, segments: 8}
        xyz_m: [-0.040, 0, 0.004]
  - name: part3
    mass_kg: 0.05
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.080, 0.014, 0.014]}
        xyz_m: [0, 0, 0.007]
      - box: {size_m: [0.014, 0.050, 0.014]}
        xyz_m: [0.033, 0, 0.007]
      - hull: {points_m: [[-0.040, -0.007, 0.014], [-0.040, 0.007, 0.014], [-0.010, -0.007, 0.014],
                          [-0.010, 0.007, 0.014], [-0.040, -0.007, 0.034], [-0.040, 0.007, 0.034]]}
  - name: pawn
    mass_kg: 0.04
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - cylinder: {radius_m: 0.020, height_m: 0.010}
        xyz_m: [0, 0, 0.005]
      - hull: {points_m: [[0.016, 0, 0.010], [-0.016, 0, 0.010], [0, 0.016, 0.010], [0, -0.016, 0.010],
                          [0.011, 0.011, 0.010], [-0.011, -0.011, 0.010], [0.011, -0.011, 0.010],
                          [-0.011, 0.011, 0.010], [0.007, 0, 0.045], [-0.007, 0, 0.045],
                          [0, 0.007, 0.045], [0, -0.007, 0.045]]}
      - ellipsoid: {radii_m: [0.013, 0.013, 0.004]}
        xyz_m: [0, 0, 0.046]
      - sphere: {radius_m: 0.012}
        xyz_m: [0, 0, 0.060]
  - name: turbine_housing
    mass_kg: 0.08
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - ring: {inner_radius_m: 0.020, outer_radius_m: 0.030, height_m: 0.030, segments: 10}
        xyz_m: [0, 0, 0.015]
      - box: {size_m: [0.030, 0.010, 0.030]}
        xyz_m: [0.042, 0, 0.015]
      - box: {size_m: [0.010, 0.030, 0.020]}
        xyz_m: [-0.020, 0.035, 0.010]
        rpy_rad: [0, 0, 0.5]
  - name: vase
    mass_kg: 0.05
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - ring: {inner_radius_m: 0.015, outer_radius_m: 0.022, height_m: 0.020, segments: 10}
        xyz_m: [0, 0, 0.010]
      - ring: {inner_radius_m: 0.022, outer_radius_m: 0.030, height_m: 0.030, segments: 10}
        xyz_m: [0, 0, 0.035]
      - ring: {inner_radius_m: 0.010, outer_radius_m: 0.016, height_m: 0.020, segments: 10}
        xyz_m: [0, 0, 0.060]
      - cylinder: {radius_m: 0.015, height_m: 0.004}
        xyz_m: [0, 0, 0.002]
