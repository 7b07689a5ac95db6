code: E201
fails:
  - name: no mission statement at all
    mission: |
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
    expect: ["1:1"]
  - name: the mission statement is not first
    mission: |
      radio range 7
      mission m
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
    expect: ["2:1"]
  - name: an include comes before the mission statement
    files:
      main.mission: |
        include "common.mission"
        mission m
        base hb at (0, 0)
        target t1 at (3, 0)
        uav u1 at hb
      common.mission: |
        radio range 7
        move range 3
    expect: ["2:1"]
passes:
  - name: comments and blank lines may precede the mission statement
    mission: |
      # a mission with a header comment

      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
  - name: an included fragment needs no mission statement
    files:
      main.mission: |
        mission m
        include "common.mission"
        base hb at (0, 0)
        target t1 at (3, 0)
        uav u1 at hb
      common.mission: |
        radio range 7
        move range 3
