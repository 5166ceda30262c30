case: cylinder.yaml
vary:
  waves.seed: [1, 2]
statistics: [heave.median]
