# Pitch free decay of the ISSC TLP in calm water, released at 0.05 deg.
base: ../../data/issc_tlp/issc_tlp_platform.yaml
name: ISSC TLP, pitch decay from 0.05 deg
simulation:
  duration: 30.0
  time_step: 0.02
  output_step: 0.02
  initial_displacement: {pitch_deg: 0.05}
