base: cylinder.yaml
platform:
  mass: -5.0
