code: W101
fails:
  - name: a target beyond the move range of every location
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      target t2 at (9, 9)
    expect: ["7:8"]
  - name: a nofly cuts the only way
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      nofly hb -- t1
    expect: ["5:8"]
passes:
  - name: a lattice leads there
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      target t2 at (9, 9)
      waypoints from (0, 0) to (9, 9) step 3
  - name: a link leads there
    mission: |
      mission m
      radio range 20
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      target t2 at (9, 9)
      link t1 -- t2
