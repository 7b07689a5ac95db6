code: W105
fails:
  - name: a named waypoint out of everyone's reach
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      waypoint w1 at (20, 20)
    expect: ["7:10"]
passes:
  - name: a waypoint reached through a link
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      waypoint w1 at (20, 20)
      link t1 -- w1
  - name: a waypoint where a UAV starts
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      waypoint w1 at (6, 0)
      uav u1 at w1
