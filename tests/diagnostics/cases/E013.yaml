code: E013
fails:
- name: missing at before a coordinate
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 (0, 6)
  expect:
  - '7:10'
- name: missing at before a name
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 hb
  expect:
  - '6:8'
passes:
- name: at present
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0, 6)
