# Household set (paper Sec. V-B): 12 items from the ACRV Picking Benchmark and YCB.
# The project's own procedural stand-ins: compounds of primitives and generated hulls
# with the real items' approximate sizes and masses. Deformable items (teddy_bear,
# cable) are rigid stand-ins. no_depth_return marks what the paper calls perceptually
# challenging for the SR300 (black clamp, black screwdriver handle; a part may override
# its object's flag, as the screwdriver's metal shaft does).
# Held to the paper's result: its household set failed at most 10 of 120 static
# attempts (Sec. VI-A), so its clamp, screwdriver and cable were graspable.
#  - The black parts return depth on part of their surface: 0.5 of their pixels return
#    none (an assumption; in the twin of the time, at 50 solver iterations, 0.5 and
#    0.7 gave 28 and 25 of these 40 attempts, full dropout 4 of 40, none 29 of 40).
#  - The cable is a loose coil 16 mm high with a free end: the paper's gripper cannot
#    grasp anything lower than 15 mm (Sec. V-A), so its cable did not lie as one flat
#    strand.
# Object frame: origin near the centre, lying on the table in its natural pose.
set: household
description: "12 household objects of varying size, shape and difficulty (GG-CNN Sec. V-B)"
objects:
  - name: mug
    mass_kg: 0.30
    friction: 0.8
    scale: 1.0
    no_depth_return: false
    parts:
      - ring: {inner_radius_m: 0.035, outer_radius_m: 0.040, height_m: 0.090, segments: 12}
        xyz_m: [0, 0, 0.045]
      - cylinder: {radius_m: 0.036, height_m: 0.006}
        xyz_m: [0, 0, 0.003]
      - ring: {inner_radius_m: 0.018, outer_radius_m: 0.026, height_m: 0.012, arc_rad: 3.1416, segments: 5}
        xyz_m: [0.038, 0, 0.050]
        rpy_rad: [-1.5708, -1.5708, 0]
  - name: screwdriver
    mass_kg: 0.08
    friction: 0.8
    scale: 1.0
    no_depth_return: 0.5         # black handle: half its pixels return no depth
    parts:
      - cylinder: {radius_m: 0.014, height_m: 0.090}
        xyz_m: [-0.050, 0, 0]
        rpy_rad: [0, 1.5708, 0]
      - cylinder: {radius_m: 0.003, height_m: 0.100}
        xyz_m: [0.045, 0, 0]
        rpy_rad: [0, 1.5708, 0]
        no_depth_return: false   # the metal shaft returns depth
  - name: marker
    mass_kg: 0.015
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - cylinder: {radius_m: 0.009, height_m: 0.120}
        rpy_rad: [0, 1.5708, 0]
      - cylinder: {radius_m: 0.010, height_m: 0.030}
        xyz_m: [0.058, 0, 0]
        rpy_rad: [0, 1.5708, 0]
  - name: die
    mass_kg: 0.012
    friction: 0.7
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.025, 0.025, 0.025]}
  - name: golf_ball
    mass_kg: 0.046
    friction: 0.6
    rolling_friction_m: 0.002
    spinning_friction_m: 0.0005  # a point contact: see ObjectSpec::spinning_friction
    scale: 1.0
    no_depth_return: false
    parts:
      - sphere: {radius_m: 0.0214}
  - name: clamp
    mass_kg: 0.06
    friction: 0.8
    scale: 1.0
    no_depth_return: 0.5         # black plastic: half its pixels return no depth
    parts:
      - box: {size_m: [0.080, 0.012, 0.020]}
        xyz_m: [-0.010, 0.012, 0]
        rpy_rad: [0, 0, 0.20]
      - box: {size_m: [0.080, 0.012, 0.020]}
        xyz_m: [-0.010, -0.012, 0]
        rpy_rad: [0, 0, -0.20]
      - cylinder: {radius_m: 0.012, height_m: 0.024}
        xyz_m: [0.030, 0, 0]
      - box: {size_m: [0.030, 0.008, 0.016]}
        xyz_m: [0.050, 0.006, 0]
      - box: {size_m: [0.030, 0.008, 0.016]}
        xyz_m: [0.050, -0.006, 0]
  - name: teddy_bear
    mass_kg: 0.05
    friction: 1.0
    scale: 1.0
    no_depth_return: false
    parts:
      - ellipsoid: {radii_m: [0.035, 0.040, 0.025]}
      - sphere: {radius_m: 0.028}
        xyz_m: [0, 0.060, 0.004]
      - sphere: {radius_m: 0.010}
        xyz_m: [0.020, 0.082, 0.006]
      - sphere: {radius_m: 0.010}
        xyz_m: [-0.020, 0.082, 0.006]
      - capsule: {radius_m: 0.011, height_m: 0.030}
        xyz_m: [0.042, 0.015, 0]
        rpy_rad: [0, 1.5708, 0.6]
      - capsule: {radius_m: 0.011, height_m: 0.030}
        xyz_m: [-0.042, 0.015, 0]
        rpy_rad: [0, 1.5708, -0.6]
      - capsule: {radius_m: 0.012, height_m: 0.025}
        xyz_m: [0.020, -0.048, 0]
        rpy_rad: [1.5708, 0, 0]
      - capsule: {radius_m: 0.012, height_m: 0.025}
        xyz_m: [-0.020, -0.048, 0]
        rpy_rad: [1.5708, 0, 0]
  - name: cable
    mass_kg: 0.05
    friction: 0.9
    scale: 1.0
    no_depth_return: false
    parts:
      - ring: {inner_radius_m: 0.030, outer_radius_m: 0.040, height_m: 0.016, segments: 16}
      - chain:  # the free end
          radius_m: 0.003
          points_m: [[0.040, 0.00, -0.005], [0.07, 0.02, -0.005], [0.10, 0.00, -0.005],
                     [0.12, 0.03, -0.005]]
  - name: duct_tape
    mass_kg: 0.15
    friction: 0.8
    rolling_friction_m: 0.003
    scale: 1.0
    no_depth_return: false
    parts:
      - ring: {inner_radius_m: 0.038, outer_radius_m: 0.055, height_m: 0.048, segments: 16}
  - name: toothbrush
    mass_kg: 0.02
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - box: {size_m: [0.150, 0.014, 0.010]}
      - box: {size_m: [0.030, 0.014, 0.014]}
        xyz_m: [0.060, 0, 0.010]
  - name: rubber_duck
    mass_kg: 0.03
    friction: 0.9
    scale: 1.0
    no_depth_return: false
    parts:
      - ellipsoid: {radii_m: [0.040, 0.030, 0.025]}
        xyz_m: [0, 0, 0.025]
      - sphere: {radius_m: 0.020}
        xyz_m: [0.025, 0, 0.058]
      - ellipsoid: {radii_m: [0.012, 0.009, 0.004]}
        xyz_m: [0.048, 0, 0.055]
  - name: ball
    mass_kg: 0.06
    friction: 0.8
    rolling_friction_m: 0.003
    spinning_friction_m: 0.0005
    scale: 1.0
    no_depth_return: false
    parts:
      - sphere: {radius_m: 0.033}
