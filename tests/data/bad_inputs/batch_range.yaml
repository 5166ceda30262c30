case: cylinder.yaml
vary:
  simulation.duration: {from: 1, to: 2}
statistics: [heave.max]
