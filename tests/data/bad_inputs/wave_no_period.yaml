base: cylinder.yaml
waves:
  type: regular
  height: 2.0
