# The same wave by the potential method: tlp_regular_15s.yaml with radiation
# and diffraction from the HAMS database of the ISSC TLP (450 m depth). The
# database path is relative to this file; every other potential key keeps
# its default (docs/case_reference.md#potential).
base: tlp_regular_15s.yaml
name: ISSC TLP, regular 2 m 15 s, no current, potential method
method: potential
potential:
  database: ../../data/issc_tlp/issc_tlp_h450
