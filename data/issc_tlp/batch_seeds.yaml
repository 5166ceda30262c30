# A seed study of the paper's irregular sea (docs/batch.md): the TLP in the
# Bretschneider sea Hs 11.4 m, Tp 15 s with the 0.91 m/s current, over 20
# random phase sets. The maxima vary from seed to seed; their spread says
# how far one 600 s realisation can be trusted.
name: ISSC TLP, Bretschneider sea, 20 seeds
case: bretschneider_current.yaml
vary:
  waves.seed: {from: 1, to: 20, step: 1}
statistics:
  - tendon_t1_tension.max
  - tendon_t1_tension.min
  - surge.max
  - surge.std
  - pitch.std
statistics_from: ramp       # skip the 30 s ramp
