base: cylinder.yaml
simulation:
  duration: -1.0
