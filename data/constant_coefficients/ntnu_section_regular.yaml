# The NTNU 2D section (../ntnu_2d_section/section.yaml: the 0.586 m model free
# in sway, heave and roll on its rig) in a regular wave of T = 0.8976 s (run
# 3101_3's period), H = 0.024 m, by the potential method with constant
# coefficients instead of a database: what a case looks like when a test
# gives A, B and the excitation at one frequency only.
#
# Where the numbers come from: the section's HAMS database
# (../ntnu_2d_section/upstream/bem/ntnu_section.1 and .3), the row
# PER = 8.975979E-01 s (omega = 7.000 rad/s), dimensionalised as the reader
# does with rho = 1000 kg/m^3, g = 9.80665 m/s^2, ULEN = 1:
#   A = Abar rho              A22 = 8.506231E-03 -> 8.506231 kg
#   B = Bbar rho omega        B22 = 3.794006E-02 -> 265.5804 kg/s
#   |X| = |Xbar| rho g        sway 1.486222E-01 -> 1457.486 N/m, 66.38470 deg
# The file's sway-roll pairs (2,4) and (4,2) differ (A 5.953981E-04 and
# 6.665726E-04, a mesh limit: the database's README), so the map form's
# symmetric entry holds their mean. tests/constant_coefficients_test.cc checks
# every number against the database.
base: ../ntnu_2d_section/section.yaml
name: NTNU 2D section, regular T 0.8976 s H 0.024 m, constant coefficients
waves:
  type: regular
  heading_deg: 90.0              # waves travel +y, as in the flume
  height: 0.024                  # m
  period: 0.8975979              # s: the coefficients' period
potential:
  database:                      # the base's database removed ...
  tau_max:                       # ... with its kernel's key
  constant:
    period: 0.8975979            # s: where the coefficients hold
    heading_deg: 90.0            # the excitation's wave heading
    added_mass:                  # about reference_point [kg, kg m, kg m^2]
      sway: 8.506231
      heave: 37.76671
      roll: 0.1805675
      sway_roll: 0.6309854       # mean of 0.5953981 and 0.6665726
    damping:                     # [kg/s, kg m/s, kg m^2/s]
      sway: 265.5804
      heave: 45.35031
      roll: 0.7186585
      sway_roll: 13.79905        # mean of 13.71429 and 13.88382
    excitation:                  # per metre of wave amplitude; the force
      sway: {magnitude: 1457.486, phase_deg: 66.38470}   # leads the
      heave: {magnitude: 657.6257, phase_deg: 57.27899}  # elevation at the
      roll: {magnitude: 76.81977, phase_deg: 68.48280}   # reference point
    excitation_kind: total       # the .3 file's total excitation
simulation:
  duration: 20.0
  ramp_time: 5.0
