base: cylinder.yaml
simulation:
  output_step: 0.07
