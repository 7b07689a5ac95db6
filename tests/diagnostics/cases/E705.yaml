code: E705
fails:
- name: a flow from a relay to itself
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    traffic r1 -> r1 rate 1
  expect: ['8:1']
passes:
- name: a flow between two nodes
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    traffic r1 -> hb rate 1
