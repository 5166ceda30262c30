base: cycle_b.yaml
