# User meshes from the shared data folder (never copied into the repository): any OBJ
# or STL joins a set like this. decomposition: given = each 'o'/'g' of the file is one
# convex part (VHACD outputs); hull = one convex hull of all vertices; hacd = a convex
# decomposition computed by HACD on load (optional max_hulls: 16, concavity_m: 0.01).
set: shared_meshes
description: "Dex-Net adversarial, YCB-type (OCRTOC) and Bullet random_urdfs meshes from ${GGTWIN_SHARED_DATA}"
objects:
  - name: dexnet_pawn
    mass_kg: 0.04
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - mesh: {file: "${GGTWIN_SHARED_DATA}/objects_dexnet_adversarial/pawn.obj", decomposition: hacd}
  - name: dexnet_bar_clamp
    mass_kg: 0.06
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - mesh: {file: "${GGTWIN_SHARED_DATA}/objects_dexnet_adversarial/bar_clamp.obj", decomposition: hacd}
  - name: dexnet_gearbox
    mass_kg: 0.09
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - mesh: {file: "${GGTWIN_SHARED_DATA}/objects_dexnet_adversarial/gearbox_from_graspit_iv.obj", decomposition: hacd}
  - name: ycb_mug
    mass_kg: 0.30
    friction: 0.8
    scale: 1.0
    no_depth_return: false
    parts:
      - mesh: {file: "${GGTWIN_SHARED_DATA}/objects_ocrtoc_ycb/mug/collision.obj", decomposition: given}
  - name: ycb_screwdriver
    mass_kg: 0.08
    friction: 0.8
    scale: 1.0
    no_depth_return: true
    parts:
      - mesh: {file: "${GGTWIN_SHARED_DATA}/objects_ocrtoc_ycb/flat_screwdriver/collision.obj", decomposition: given}
  - name: ycb_marker
    mass_kg: 0.015
    friction: 0.6
    scale: 1.0
    no_depth_return: false
    parts:
      - mesh: {file: "${GGTWIN_SHARED_DATA}/objects_ocrtoc_ycb/large_marker/collision.obj", decomposition: given}
  - name: ycb_clamp
    mass_kg: 0.06
    friction: 0.8
    scale: 1.0
    no_depth_return: true
    parts:
      - mesh: {file: "${GGTWIN_SHARED_DATA}/objects_ocrtoc_ycb/medium_clamp/collision.obj", decomposition: given}
  - name: random_000
    mass_kg: 0.1
    friction: 0.8
    scale: 0.015                # as in its URDF
    no_depth_return: false
    parts:
      - mesh: {file: "${GGTWIN_SHARED_DATA}/bullet3_pybullet_data/random_urdfs/000/000.obj", decomposition: given}
  - name: random_001
    mass_kg: 0.1
    friction: 0.8
    scale: 0.015
    no_depth_return: false
    parts:
      - mesh: {file: "${GGTWIN_SHARED_DATA}/bullet3_pybullet_data/random_urdfs/001/001.obj", decomposition: given}
  - name: random_002
    mass_kg: 0.1
    friction: 0.8
    scale: 0.015
    no_depth_return: false
    parts:
      - mesh: {file: "${GGTWIN_SHARED_DATA}/bullet3_pybullet_data/random_urdfs/002/002.obj", decomposition: given}
