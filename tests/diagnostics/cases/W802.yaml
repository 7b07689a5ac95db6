code: W802
fails:
  - name: cell, altitude and step duration without origin
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      cell 25 m
      altitude 60 m
      step duration 10 s
    expect: ["7:1", "8:1", "9:1"]
passes:
  - name: with origin
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 25 m
      altitude 60 m
