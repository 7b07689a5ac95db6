code: E704
fails:
- name: a target as a source and a waypoint as a destination
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    waypoint w1 at (3, 3)
    traffic t1 -> w1 rate 1
  expect: ['9:9', '9:15']
passes:
- name: base, relays and UAVs are radio nodes
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    traffic r1 -> hb rate 1
    traffic u1 -> r1 rate 1
    traffic hb -> u1 rate 1
