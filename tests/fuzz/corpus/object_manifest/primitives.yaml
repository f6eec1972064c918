set: fuzz_seed
description: "two primitives"
objects:
  - name: block
    mass_kg: 0.1
    friction: 0.8
    parts:
      - box: {size_m: [0.05, 0.03, 0.04]}
        xyz_m: [0, 0, 0.02]
  - name: can
    mass_kg: 0.2
    parts:
      - cylinder: {radius_m: 0.03, height_m: 0.1}
        xyz_m: [0, 0, 0.05]
        rpy_rad: [0, 0, 0.3]
