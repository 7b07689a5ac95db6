code: E802
fails:
  - name: longitude beyond 180
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.397742, 208.545594
      cell 25 m
    expect: ["7:19"]
  - name: longitude below -180
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 0, -180.5
      cell 25 m
    expect: ["7:11"]
passes:
  - name: the antimeridian from both sides
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin -16.5, 180
      cell 25 m
  - name: minus 180 is a longitude too
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin -16.5, -180.0
      cell 25 m
