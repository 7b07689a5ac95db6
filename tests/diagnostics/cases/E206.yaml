code: E206
fails:
  - name: two horizons
    mission: |
      mission m
      radio range 7
      move range 3
      horizon 20
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      horizon 30
    expect: ["8:1"]
  - name: two radio ranges and two optimize lines
    mission: |
      mission m
      radio range 7
      move range 3
      radio range 8
      optimize length
      optimize staleness
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
    expect: ["4:1", "6:1"]
  - name: a second mission statement in an included file
    files:
      main.mission: |
        mission m
        radio range 7
        move range 3
        include "other.mission"
        base hb at (0, 0)
        target t1 at (3, 0)
        uav u1 at hb
      other.mission: |
        mission other
    expect: ["other.mission:1:1"]
  - name: a network setting given twice
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      relay r1 at (0, 6)
      target t1 at (3, 0)
      uav u1 at hb
      network bandwidth 2
      network bandwidth 3
      picture size 2
      picture size 2
    expect: ["9:1", "11:1"]
  - name: two lost-link behaviours
    mission: |
      mission m
      radio range 7
      move range 3
      lost link hold
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      lost link return
    expect: ["8:1"]
  - name: plans shared twice
    mission: |
      mission m
      radio range 7
      move range 3
      share plans
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      share plans
    expect: ["8:1"]
  - name: plans shared again in an included file
    files:
      main.mission: |
        mission m
        radio range 7
        move range 3
        share plans
        include "common.mission"
        base hb at (0, 0)
        target t1 at (3, 0)
        uav u1 at hb
      common.mission: |
        share plans
    expect: ["common.mission:1:1"]
passes:
  - name: each singleton once
    mission: |
      mission m
        "with a description"
      radio range 7
      move range 3
      sensing range 2
      horizon 20
      optimize staleness, length
      lost link hold
      share plans
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
