code: E102
fails:
  - name: a UAV starts at a misspelt base
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at bh
    expect: ["6:11"]
  - name: an event names an undeclared relay
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 6)
      uav u1 at hb
      at step 2: fail r1, r9
    expect: ["8:21"]
  - name: a link end and an object's place are unknown
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at nowhere
      uav u1 at hb
      link t1 -- w7
    expect: ["6:13", "8:12"]
  - name: an unknown node in a flow
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      relay r1 at (0, 6)
      target t1 at (3, 0)
      uav u1 at hb
      traffic r2 -> hb rate 1
    expect: ["8:9"]
passes:
  - name: a name may be used before its declaration
    mission: |
      mission m
      radio range 7
      move range 3
      uav u1 at hb
      base hb at (0, 0)
      target t1 at (3, 0)
  - name: every used name is declared
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      relay r1 at (0, 6)
      uav u1 at hb
      at step 2: fail r1
