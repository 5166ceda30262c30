base: cylinder.yaml
simulation:
  duration: 1.0
  time_step: 2.0
