# Every experiment of the paper (Sec. VI: Table II and Fig. 8) in one run:
#   ggtwin run apps/scenarios/paper.yaml --out out/paper [--seed S] [--threads 2]
#   ggtwin report out/paper
# Each member runs into out/paper/<name>/ as `ggtwin run` would, and resumes the same
# way. `paper` gives the paper's figure for each of a member's rows; where the paper
# gives a count it is quoted as a count. expected_wall_min: measured on 2 cores with
# --threads 2, seed 1 (an AMD EPYC with AVX-512; docs/results.md).
name: paper
description: "GG-CNN (RSS 2018) Sec. VI: static, dynamic, clutter and kinematic-error experiments"
suite:
  - scenario: static_household.yaml
    expected_wall_min: 2.6
    paper: {closed_loop: "109/120", open_loop: "110/120"}
  - scenario: static_adversarial.yaml
    expected_wall_min: 1.9
    paper: {closed_loop: "65/80", open_loop: "67/80"}
  - scenario: dynamic_household.yaml
    expected_wall_min: 2.5
    paper: {closed_loop: "106/120"}
  - scenario: dynamic_adversarial.yaml
    expected_wall_min: 1.5
    paper: {closed_loop: "66/80"}
  - scenario: viereck_singulated.yaml
    expected_wall_min: 0.6
    paper: {closed_loop: "40/40"}
  - scenario: clutter.yaml
    expected_wall_min: 3.5
    paper: {closed_loop: "83/96"}
  - scenario: dynamic_clutter.yaml
    expected_wall_min: 2.8
    paper: {closed_loop: "76/94"}
  # Fig. 8 is a plot: the paper states sigma = 0 as its static baseline and, at
  # sigma = 0.15, 73 % and 68 % for the closed loop (household, adversarial) and 38 %
  # for the open loop's worst case (one figure, given here for both sets). The sigma = 0
  # attempts are the static members' (the same rig, seeds and attempts): taken, not rerun.
  - scenario: kinematic_error.yaml
    expected_wall_min: 10.9
    baseline: [static_household, static_adversarial]
    paper:
      household/closed_loop/0: "109/120"
      household/open_loop/0: "110/120"
      adversarial/closed_loop/0: "65/80"
      adversarial/open_loop/0: "67/80"
      household/closed_loop/0.15: "73 %"
      adversarial/closed_loop/0.15: "68 %"
      household/open_loop/0.15: "38 %"
      adversarial/open_loop/0.15: "38 %"
