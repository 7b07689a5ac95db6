code: E010
fails:
- name: a link without --
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    link hb (3, 0)
  expect:
  - '7:9'
- name: extra words after a statement
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    horizon 40 steps
  expect:
  - '7:12'
- name: a trailing comma continues the statement
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0, 6)
    at step 2: fail r1,
    at step 3: repair r1
  expect:
  - '8:19'
- name: a statement that starts with a number
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    7
  expect:
  - '7:1'
- name: a unit after a range
  mission: |
    mission m
    radio range 800 m
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
  expect:
  - '2:17'
- name: a decimal coordinate (grid units are whole numbers)
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (6.5, 0)
  expect:
  - '7:15'
passes:
- name: a link with --
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    link hb -- (3, 0)
