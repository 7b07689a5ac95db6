code: E012
fails:
- name: missing comma in a coordinate
  mission: |
    mission m
    base hb at (0 0)
  expect:
  - '2:15'
- name: missing comma in an event list
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0, 6)
    relay r2 at (6, 0)
    at step 2: fail r1 r2
  expect:
  - '9:20'
- name: missing comma in the objectives
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    optimize length staleness
  expect:
  - '7:17'
passes:
- name: commas present
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0, 6)
    relay r2 at (6, 0)
    at step 2: fail r1,
      r2
    optimize length, staleness
