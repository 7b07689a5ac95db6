code: E501
fails:
  - name: an event after the horizon
    mission: |
      mission m
      radio range 7
      move range 3
      horizon 10
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 6)
      uav u1 at hb
      at step 11: fail r1
    expect: ["9:9"]
  - name: an event after the default horizon of 50
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      at step 51: abort u1
    expect: ["7:9"]
  - name: a flow interval beyond the horizon
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      relay r1 at (0, 6)
      target t1 at (3, 0)
      uav u1 at hb
      horizon 10
      traffic r1 -> hb rate 1 from step 2 to step 11
    expect: ["9:45"]
passes:
  - name: events at step 0 and at the horizon
    mission: |
      mission m
      radio range 7
      move range 3
      horizon 10
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 6)
      uav u1 at hb
      at step 0: fail r1
      at step 10: repair r1
