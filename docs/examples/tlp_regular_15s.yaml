# The ISSC TLP in a small regular wave near the Bretschneider sea's peak,
# H = 2 m, T = 15 s, without current (Morison method): the companion of
# tlp_regular_15s_potential.yaml (docs/methods.md compares the two).
base: ../../data/issc_tlp/regular_current.yaml
name: ISSC TLP, regular 2 m 15 s, no current
waves:
  height: 2.0               # m
  period: 15.0              # s
current:
  speed: 0.0
simulation:
  duration: 600.0           # s; statistics over the last 300 s
  ramp_time: 100.0          # s: a slow start excites little free surge
