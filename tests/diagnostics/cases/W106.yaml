code: W106
fails:
  - name: a relay failed twice
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 3)
      uav u1 at hb
      at step 2: fail r1
      at step 4: fail r1
    expect: ["9:1"]
  - name: events about a lost UAV, and a block of a pair that is no neighbour pair
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      waypoint w1 at (9, 0)
      uav u1 at hb
      uav u2 at hb
      at step 1: lose u1
      at step 2: abort u1
      at step 3: divert u1 to t1
      at step 4: block hb -- w1
    expect: ["10:1", "11:1", "12:1"]
  - name: a UAV aborted twice and a pair blocked twice
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      at step 1: abort u1
      at step 2: block hb -- t1
      at step 3: abort u1
      at step 4: block t1 -- hb
    expect: ["9:1", "10:1"]
passes:
  - name: each event changes something
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 3)
      uav u1 at hb
      at step 1: fail r1
      at step 2: repair r1
      at step 3: fail r1
      at step 4: abort u1
      at step 5: divert u1 to t1
      at step 6: abort u1
      at step 7: block hb -- t1
      at step 8: unblock hb -- t1
      at step 9: lose u1
