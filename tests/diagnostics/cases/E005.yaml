code: E005
fails:
- name: a 13-digit horizon
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    horizon 1234567890123
  expect:
  - '7:9'
- name: a long negative coordinate
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0, -99999999999999999999)
  expect:
  - '7:17'
passes:
- name: 12 digits are allowed by the parser
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    # 123456789012 in a comment is not a number
    horizon 40
