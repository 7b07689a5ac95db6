code: E805
fails:
  - name: origin alone
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
    expect: ["7:1"]
passes:
  - name: origin with cell
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 25 m
  - name: no origin at all
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
