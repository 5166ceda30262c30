# A sea-state matrix (docs/batch.md): the TLP in Bretschneider seas of three
# significant heights by three peak periods, each with the 0.91 m/s
# current, one seed.
name: ISSC TLP, Hs x Tp matrix
case: bretschneider_current.yaml
vary:
  waves.hs: [6.0, 9.0, 11.4]
  waves.tp: [12.0, 15.0, 18.0]
combine: product            # 9 runs, tp varying fastest
statistics:
  - tendon_t1_tension.max
  - surge.max
  - heave.std
statistics_from: ramp
