code: E015
fails:
- name: a relay named relay
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay relay at (0, 6)
  expect:
  - '7:7'
- name: a UAV placed at a keyword
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at base
  expect:
  - '6:11'
- name: a keyword in an event list
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    at step 2: abort u1, step
  expect:
  - '7:22'
passes:
- name: names that contain keywords are names
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay relay_1 at (0, 6)
    relay at2 at (6, 0)
    optimize length, staleness
