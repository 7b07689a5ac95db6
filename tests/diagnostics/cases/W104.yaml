code: W104
fails:
  - name: the target is reached only after the horizon
    mission: |
      mission m
      radio range 7
      move range 3
      horizon 2
      base hb at (0, 0)
      target t1 at (3, 0)
      target t2 at (9, 0)
      waypoint w1 at (6, 0)
      uav u1 at hb
    expect: ["7:8"]
  - name: a single UAV cannot come back into radio range in time
    mission: |
      mission m
      radio range 7
      move range 3
      horizon 5
      base hb at (0, 0)
      target t1 at (3, 0)
      target t2 at (12, 0)
      waypoints from (6, 0) to (9, 0) step 3
      uav u1 at hb
    expect: ["7:8"]
  - name: no UAV can ever get within radio range of the base
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (33, 0)
      waypoint w1 at (30, 0)
      uav u1 at w1
    expect: ["5:8"]
passes:
  - name: a second UAV can act as a bridge in time
    mission: |
      mission m
      radio range 7
      move range 3
      horizon 5
      base hb at (0, 0)
      target t1 at (3, 0)
      target t2 at (12, 0)
      waypoints from (6, 0) to (9, 0) step 3
      uav u1 at hb
      uav u2 at hb
  - name: exactly enough steps
    mission: |
      mission m
      radio range 7
      move range 3
      horizon 4
      base hb at (0, 0)
      target t1 at (3, 0)
      target t2 at (9, 0)
      waypoint w1 at (6, 0)
      uav u1 at hb
