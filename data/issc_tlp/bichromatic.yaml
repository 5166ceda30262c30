# The paper's bichromatic wave group (Morison method): H1 = H2 = 5 m,
# T1 = 7 s, T2 = 7.5 s, no current. The difference period (105 s) is near
# the TLP's surge period (paper Figs. 2-5).
base: issc_tlp_platform.yaml
name: ISSC TLP, bichromatic 5 m 7 s + 5 m 7.5 s
waves:
  type: bichromatic
  heading_deg: 0.0
  stretching: wheeler
  components:
    - {height: 5.0, period: 7.0, phase_deg: 0.0}
    - {height: 5.0, period: 7.5, phase_deg: 0.0}
simulation:
  duration: 400.0
  time_step: 0.05
  output_step: 0.1
  ramp_time: 20.0
