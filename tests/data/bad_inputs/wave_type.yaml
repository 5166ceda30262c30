base: cylinder.yaml
waves:
  type: tsunami
