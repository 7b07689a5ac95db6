code: E018
fails:
- name: an equals sign
  mission: |
    mission m
    radio range = 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
  expect:
  - '2:13'
- name: a non-ASCII letter in a name
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay ré at (0, 6)
  expect:
  - '7:8'
- name: a space inside a negative number
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0, - 6)
  expect:
  - '7:17'
- name: a sign after the decimal point of a percentage
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 5% to 4.-5%
  expect: ['8:21']
passes:
- name: negative coordinates
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (-3, -6)
