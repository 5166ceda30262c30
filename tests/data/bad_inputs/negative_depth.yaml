base: cylinder.yaml
environment:
  water_depth: -50.0
