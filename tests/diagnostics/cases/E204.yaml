code: E204
fails:
  - name: no UAV
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
    expect: ["1:9"]
passes:
  - name: one UAV at a coordinate
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at (0, 0)
