base: cylinder.yaml
simulation:
  duration: 1.0
  output_step: 5.0
