code: E017
fails:
- name: a description after another statement
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    "A small mission"
  expect:
  - '7:1'
- name: two descriptions
  mission: |
    mission m "one"
    "two"
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
  expect:
  - '2:1'
passes:
- name: a description on the next line
  mission: |
    mission m
      "A small mission"   # comment
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
- name: a description on the mission line
  mission: |
    mission m "A small mission"
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
