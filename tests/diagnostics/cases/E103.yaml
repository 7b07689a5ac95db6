code: E103
fails:
  - name: a target cannot fail
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      at step 3: fail t1
    expect: ["7:17"]
  - name: a relay cannot abort
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 6)
      uav u1 at hb
      at step 3: abort r1
    expect: ["8:18"]
  - name: only a UAV can be diverted or lost
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      waypoint w1 at (6, 0)
      uav u1 at hb
      at step 3: divert hb to t1
      at step 4: lose w1
    expect: ["8:19", "9:17"]
passes:
  - name: the base, relays and UAVs are radio nodes
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 6)
      uav u1 at hb
      uav u2 at hb
      at step 2: fail hb, r1, u1
      at step 3: abort u2
