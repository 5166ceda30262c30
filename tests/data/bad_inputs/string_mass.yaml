base: cylinder.yaml
platform:
  mass: heavy
