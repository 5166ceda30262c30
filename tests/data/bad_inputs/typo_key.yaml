base: cylinder.yaml
platfrom:
  mass: 1.0
