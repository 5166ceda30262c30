base: cylinder.yaml
simulation:
  duration: 1e6
  time_step: 1e-4
