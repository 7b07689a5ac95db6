code: W803
fails:
  - name: a target 24 km east of the origin
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 2000 m
      step duration 300 s
      target t2 at (12, 0)
      waypoints from (0, 0) to (12, 0) step 3
    expect: ["7:1"]
passes:
  - name: 12 km is within the accurate radius
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 1000 m
      step duration 150 s
      target t2 at (12, 0)
      waypoints from (0, 0) to (12, 0) step 3
