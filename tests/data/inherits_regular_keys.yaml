# Changes the wave type of base_tlp.yaml but forgets to remove the base's
# regular-wave keys: an error that says how to remove them.
base: base_tlp.yaml
waves:
  type: irregular
  spectrum: bretschneider
  hs: 11.4
  tp: 15
