base: cylinder.yaml
waves:
  type: irregular
  spectrum: jonswap
  hs: 2.0
  tp: 8.0
  n_components: 1000000000
