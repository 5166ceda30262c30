base: cylinder.yaml
waves:
  type: regular
  height: -2.0
  period: 8.0
