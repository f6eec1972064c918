name: x
seed: -1
protocol:
  kind: smoke
safety:
  max_linear_mps: nan
  workspace_min_m: [1, 2]
camera: {plugin: }
