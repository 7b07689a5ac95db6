code: E403
fails:
  - name: a link from the base to its own coordinates
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      link hb -- (0, 0)
    expect: ["7:12"]
  - name: a nofly and a block from a location to itself
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      waypoint w1 at t1
      uav u1 at hb
      nofly t1 -- w1
      at step 1: block t1 -- t1
    expect: ["8:13", "9:24"]
passes:
  - name: pairs of distinct locations
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      waypoint w1 at (9, 0)
      uav u1 at hb
      link t1 -- w1
      nofly hb -- t1
