name: b
base: cycle_a.yaml
