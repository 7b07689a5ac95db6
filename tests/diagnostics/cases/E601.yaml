code: E601
fails:
  - name: a horizon beyond MAX_HORIZON
    mission: |
      mission m
      radio range 7
      move range 3
      horizon 5000
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
    expect: ["4:9"]
  - name: a coordinate and a range beyond their limits
    mission: |
      mission m
      radio range 2000000
      move range 3
      base hb at (0, 0)
      target t1 at (2000000, 0)
      uav u1 at hb
    expect: ["2:13", "5:15"]
  - name: a lattice of 4 * 10^12 waypoints is refused from its bounds
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      waypoints from (-1000000, -1000000) to (1000000, 1000000) step 1
    expect: ["7:1"]
  - name: network numbers beyond their limits
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      relay r1 at (0, 6)
      target t1 at (3, 0)
      uav u1 at hb
      network bandwidth 1000001
      picture size 10001
      traffic r1 -> hb rate 10001
    expect: ["8:19", "9:14", "10:23"]
  - name: too many flows
    limits: {MAX_FLOWS: 1}
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      relay r1 at (0, 6)
      target t1 at (3, 0)
      uav u1 at hb
      traffic r1 -> hb rate 1
      traffic hb -> r1 rate 1
    expect: ["9:1"]
passes:
  - name: numbers at their limits
    mission: |
      mission m
      radio range 1000000
      move range 1000000
      horizon 1000
      base hb at (-1000000, 0)
      target t1 at (1000000, 0)
      uav u1 at hb
  - name: network numbers at their limits
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      relay r1 at (0, 6)
      target t1 at (3, 0)
      uav u1 at hb
      network bandwidth 1000000
      picture size 10000
      traffic r1 -> hb rate 10000
