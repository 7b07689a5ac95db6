code: E303
fails:
  - name: a misspelt objective
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      optimize length, stalenes
    expect: ["7:18"]
  - name: an objective listed twice
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      optimize length, length
    expect: ["7:18"]
passes:
  - name: staleness first
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      optimize staleness, length
  - name: a single objective
    mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      optimize staleness
