# Surge free decay of the ISSC TLP in calm water: released from rest 2 m
# downstream of its equilibrium. The only damping is the members' drag on
# the relative velocity (C_d = 1).
base: ../../data/issc_tlp/issc_tlp_platform.yaml
name: ISSC TLP, surge decay from 2 m
simulation:
  duration: 400.0
  time_step: 0.05
  output_step: 0.5
  initial_displacement: {surge: 2.0}     # m; also sway, heave, roll_deg, ...
