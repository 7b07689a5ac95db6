code: E502
fails:
  - name: a repair of a relay that never failed
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 6)
      uav u1 at hb
      at step 4: repair r1
    expect: ["8:1"]
  - name: a repair at the step of the failure, and a repair after one already happened
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 6)
      uav u1 at hb
      at step 2: fail r1
      at step 2: repair r1
      at step 5: fail hb
      at step 6: repair hb
      at step 7: repair hb
    expect: ["9:1", "12:1"]
  - name: a lost UAV cannot be repaired
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      at step 3: lose u1
      at step 5: repair u1
    expect: ["8:1"]
  - name: an unblock of a pair that is not blocked
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      at step 3: unblock hb -- t1
    expect: ["7:1"]
passes:
  - name: fail then repair, block then unblock, written out of order
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 6)
      uav u1 at hb
      at step 8: repair r1
      at step 2: fail r1
      at step 1: block hb -- t1
      at step 4: unblock t1 -- hb
      at step 6: fail u1
      at step 9: repair u1
