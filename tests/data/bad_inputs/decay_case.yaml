base: cylinder.yaml
simulation:
  duration: 40.0
  initial_displacement: {heave: 0.5}
