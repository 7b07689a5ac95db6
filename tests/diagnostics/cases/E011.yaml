code: E011
fails:
- name: a misspelt relay
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    reley r1 at (0, 6)
  expect:
  - '7:1'
- name: an event word without at step
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0, 6)
    fail r1
  expect:
  - '8:1'
- name: a keyword glued to a name
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    linkhb -- (3, 0)
  expect:
  - '7:1'
- name: a keyword in capitals (a case slip)
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    UAV u1 at hb
  expect:
  - '6:1'
- name: several misspelt statements, all reported in one run
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    reley r1 at (0, 6)
    Relay r2 at (6, 0)
  expect:
  - '7:1'
  - '8:1'
passes:
- name: the right keyword
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0, 6)
