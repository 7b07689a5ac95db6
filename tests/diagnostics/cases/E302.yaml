code: E302
fails:
  - name: the step does not reach the end
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      waypoints from (0, 0) to (10, 9) step 3
    expect: ["7:26"]
  - name: the end lies before the start
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      waypoints from (9, 9) to (0, 9) step 3
    expect: ["7:26"]
passes:
  - name: inclusive bounds reached by the step, negative start
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      waypoints from (-6, -3) to (9, 9) step 3
  - name: a single-point lattice
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      waypoints from (6, 6) to (6, 6) step 5
