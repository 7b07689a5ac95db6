code: E801
fails:
  - name: latitude beyond the pole
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 147.397742, 8.545594
      cell 25 m
    expect: ["7:8"]
  - name: negative latitude beyond the south pole
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin -90.0001, 8
      cell 25 m
    expect: ["7:8"]
passes:
  - name: the poles themselves and the equator
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 90, 0
      cell 25 m
  - name: a southern latitude
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin -33.946111, 151.177222
      cell 25 m
