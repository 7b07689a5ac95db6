code: E804
fails:
  - name: cell without unit
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 25
    expect: ["8:6"]
  - name: wrong units are pointed at
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 0.5 km
      altitude 200 ft
      step duration 10 m
    expect: ["8:10", "9:14", "10:18"]
passes:
  - name: metres and seconds, also touching the number
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      origin 47.4, 8.5
      cell 25m
      altitude 60 m
      step duration 10s
