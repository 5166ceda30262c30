base: cycle_b.yaml
name: a
