name: x
protocol:
  kind: smoke
arm: &r {plugin: a}
gripper: *r
<<: {camera: c}
