code: E203
fails:
  - name: no target
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      uav u1 at hb
    expect: ["1:9"]
passes:
  - name: one target
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
