base: cylinder.yaml
platform:
  mass: 1e308
