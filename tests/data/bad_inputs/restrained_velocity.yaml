base: cylinder.yaml
platform:
  restrained: [heave]
simulation:
  initial_velocity: {heave: 1.0}
