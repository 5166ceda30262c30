base: cylinder.yaml
members:
  - name: hull
    end_a: [0.0, 0.0, -5.0]
    end_b: [0.0, 0.0, -5.0]
    diameter: 10.0
