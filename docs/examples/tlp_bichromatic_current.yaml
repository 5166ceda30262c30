# The paper's bichromatic wave group with the 0.91 m/s current added: a case
# whose base is itself a case (bichromatic.yaml, whose base is the platform).
base: ../../data/issc_tlp/bichromatic.yaml
name: ISSC TLP, bichromatic 5 m 7 s + 5 m 7.5 s, current 0.91 m/s
current:
  speed: 0.91               # m/s at the SWL
  direction_deg: 0.0        # direction the current flows to, from x
