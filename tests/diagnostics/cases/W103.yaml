code: W103
fails:
  - name: a relay on a target
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      relay r1 at (3, 0)
    expect: ["7:7"]
  - name: two targets and a target on the base
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      target t2 at t1
      target t3 at (0, 0)
      uav u1 at hb
    expect: ["6:8", "7:8"]
passes:
  - name: waypoints and UAVs may share locations
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      waypoint home at hb
      waypoint corner at (3, 3)
      waypoints from (0, 0) to (3, 3) step 3
      uav u1 at hb
      uav u2 at hb
