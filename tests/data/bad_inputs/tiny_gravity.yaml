base: cylinder.yaml
environment:
  gravity: 5e-324
