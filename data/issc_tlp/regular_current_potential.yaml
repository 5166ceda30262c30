# The paper's regular-wave case by the potential method: radiation and
# diffraction from the HAMS database (450 m depth), Froude-Krylov,
# hydrostatics and drag from the members (C_a off), memory truncated at 30 s.
base: regular_current.yaml
name: ISSC TLP, regular 5 m 7 s, current 0.91 m/s, potential method
method: potential
potential:
  database: issc_tlp_h450          # .1 .3 .hst beside this file
  reference_point: [0.0, 0.0, 0.0] # platform centre on the SWL
  tau_max: 30.0
