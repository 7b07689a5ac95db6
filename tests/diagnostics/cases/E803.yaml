code: E803
fails:
  - name: a cell of 0 m
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 0 m
    expect: ["8:6"]
  - name: negative altitude and zero step duration
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 25 m
      altitude -10 m
      step duration 0.0 s
    expect: ["9:10", "10:15"]
  - name: a cell beyond the limit
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 100001 m
    expect: ["8:6"]
passes:
  - name: decimal measures
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 12.5 m
      altitude 0.5 m
      step duration 2.5 s
