code: W801
fails:
  - name: 300 m in 10 s
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 100 m
    expect: ["7:1"]
  - name: a long link counts too
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      target t2 at (30, 0)
      link t1 -- t2
      origin 47.4, 8.5
      cell 10 m
    expect: ["9:1"]
passes:
  - name: 300 m in 20 s
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 100 m
      step duration 20 s
  - name: the default step of 10 s with small cells
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 25 m
