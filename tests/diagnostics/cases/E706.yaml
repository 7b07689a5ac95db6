code: E706
fails:
- name: the interval ends before it starts
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    traffic r1 -> hb rate 1 from step 9 to step 3
  expect: ['8:45']
passes:
- name: a one-step interval
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    traffic r1 -> hb rate 1 from step 3 to step 3
