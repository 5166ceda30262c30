base: cylinder.yaml
platform:
  restrained: [surge, sideways]
