code: E301
fails:
  - name: horizon zero
    mission: |
      mission m
      radio range 7
      move range 3
      horizon 0
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
    expect: ["4:9"]
  - name: negative radio range and zero move range
    mission: |
      mission m
      radio range -1
      move range 0
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
    expect: ["2:13", "3:12"]
  - name: lattice step zero
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      waypoints from (0, 0) to (9, 9) step 0
    expect: ["7:38"]
  - name: zero bandwidth, picture size and rate
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      relay r1 at (0, 6)
      target t1 at (3, 0)
      uav u1 at hb
      network bandwidth 0
      picture size 0
      traffic r1 -> hb rate 0
    expect: ["8:19", "9:14", "10:23"]
passes:
  - name: positive numbers everywhere
    mission: |
      mission m
      radio range 1
      move range 1
      sensing range 1
      horizon 1
      base hb at (0, 0)
      target t1 at (1, 0)
      uav u1 at hb
      waypoints from (0, 0) to (1, 1) step 1
  - name: the smallest network numbers
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      relay r1 at (0, 6)
      target t1 at (3, 0)
      uav u1 at hb
      network bandwidth 1
      picture size 1
      traffic r1 -> hb rate 1
