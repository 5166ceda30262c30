# Derived from base_tlp.yaml: deeper water, one more member (lists are
# replaced whole), irregular waves (the base's regular-wave keys are removed
# with empty values), a shorter run.
base: base_tlp.yaml
name: derived_irregular
environment:
  water_depth: 450
members:
  - name: column
    end_a: [0, 0, -35]
    end_b: [0, 0, 20]
    diameter: 18
  - name: pontoon
    end_a: [-30, 0, -30]
    end_b: [30, 0, -30]
    diameter: 8
waves:
  type: irregular
  height:
  period:
  spectrum: bretschneider
  hs: 11.4
  tp: 15
simulation:
  duration: 200
