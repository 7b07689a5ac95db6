code: E401
fails:
  - name: a UAV starts where nothing stands
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at (1, 1)
    expect: ["6:11"]
  - name: a UAV is not a location
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      uav u2 at u1
      relay r1 at u1
    expect: ["7:11", "8:13"]
  - name: link, nofly, divert and block ends must be locations
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      link hb -- (5, 5)
      nofly (4, 4) -- t1
      at step 2: divert u1 to (2, 2)
      at step 3: block u1 -- t1
    expect: ["7:12", "8:7", "9:25", "10:18"]
passes:
  - name: places on lattice points and named objects
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (6, 0)
      waypoints from (0, 0) to (6, 6) step 3
      uav u1 at (3, 3)
      link hb -- (6, 6)
      nofly (3, 0) -- (3, 3)
      at step 2: divert u1 to (0, 6)
      at step 3: block hb -- (3, 0)
