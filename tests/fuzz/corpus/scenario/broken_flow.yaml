name: x
protocol: {kind: smoke
camera: [
