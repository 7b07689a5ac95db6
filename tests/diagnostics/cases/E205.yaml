code: E205
fails:
  - name: no move range
    mission: |
      mission m
      radio range 7
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
    expect: ["1:9"]
  - name: neither range, once each
    mission: |
      mission m
      sensing range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
    expect: ["1:9", "1:9"]
passes:
  - name: both ranges, sensing range defaulted
    mission: |
      mission m
      move range 3
      radio range 7
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
