base: cycle_a.yaml
