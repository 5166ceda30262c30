# The paper's irregular sea by the potential method: Bretschneider
# Hs = 11.4 m, Tp = 15 s, current 0.91 m/s; radiation and diffraction from the
# HAMS database (450 m depth), Froude-Krylov, hydrostatics and drag from the
# members (C_a off), memory truncated at 30 s.
base: bretschneider_current.yaml
name: ISSC TLP, Bretschneider Hs 11.4 m Tp 15 s, current 0.91 m/s, potential method
method: potential
potential:
  database: issc_tlp_h450          # .1 .3 .hst beside this file
  reference_point: [0.0, 0.0, 0.0] # platform centre on the SWL
  tau_max: 30.0
