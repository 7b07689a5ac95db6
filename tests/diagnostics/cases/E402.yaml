code: E402
fails:
  - name: two objects placed at each other
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at w1
      waypoint w1 at t1
      uav u1 at hb
    expect: ["5:8"]
  - name: an object placed at itself
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at r1
      uav u1 at hb
    expect: ["6:7"]
passes:
  - name: a chain of placements that ends at a coordinate
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      relay r1 at w2
      waypoint w2 at w1
      waypoint w1 at (3, 0)
      target t1 at w1
      uav u1 at r1
