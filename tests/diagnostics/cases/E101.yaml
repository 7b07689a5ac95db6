code: E101
fails:
  - name: a relay reuses a target's name
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay t1 at (0, 3)
      uav u1 at hb
    expect: ["6:7"]
  - name: a UAV reuses the base's name
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav hb at (0, 0)
      uav u1 at hb
    expect: ["6:5"]
  - name: three declarations of one name give two diagnostics
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      waypoint w at (6, 0)
      waypoint w at (9, 0)
      relay w at (0, 6)
      uav u1 at hb
    expect: ["7:10", "8:7"]
  - name: the duplicate is in an included file
    files:
      main.mission: |
        mission m
        radio range 7
        move range 3
        base hb at (0, 0)
        target t1 at (3, 0)
        uav u1 at hb
        include "other.mission"
      other.mission: |
        relay hb at (0, 6)
    expect: ["other.mission:1:7"]
passes:
  - name: distinct names
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 3)
      uav u1 at hb
  - name: names are case-sensitive
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      target T1 at (0, 3)
      uav u1 at hb
