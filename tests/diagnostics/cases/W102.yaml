code: W102
fails:
  - name: a relay far from every location a UAV can reach
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      relay r1 at (40, 40)
    expect: ["7:7"]
  - name: two relays linked to each other but to nothing a UAV reaches
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      relay r1 at (40, 40)
      relay r2 at (40, 45)
    expect: ["7:7", "8:7"]
passes:
  - name: a relay linked through another relay to the UAVs' area
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      relay r1 at (0, 6)
      relay r2 at (0, 13)
