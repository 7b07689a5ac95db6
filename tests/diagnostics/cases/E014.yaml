code: E014
fails:
- name: the next statement runs into the parenthesis
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0, 6
    relay r2 at (6, 0)
  expect:
  - '8:1'
- name: the file ends inside the parenthesis
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0,
  expect:
  - '7:16'
passes:
- name: a coordinate across two lines
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0,
      6)
