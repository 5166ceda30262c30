# A candidate run for the design example (design.yaml): the worked
# example's truth (truth.yaml) in a 10 s wave of the same height.
base: truth.yaml
name: ISSC TLP, regular 5 m 10 s, current 0.91 m/s (design candidate)
waves:
  period: 10.0
