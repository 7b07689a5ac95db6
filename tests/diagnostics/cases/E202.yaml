code: E202
fails:
  - name: no base
    mission: |
      mission m
      radio range 7
      move range 3
      target t1 at (3, 0)
      uav u1 at (3, 0)
    expect: ["1:9"]
  - name: two bases
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      base hq at (6, 0)
      target t1 at (3, 0)
      uav u1 at hb
    expect: ["5:6"]
passes:
  - name: exactly one base
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
