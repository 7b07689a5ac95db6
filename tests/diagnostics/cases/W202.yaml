code: W202
fails:
- name: total loss
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 100% to 100%
  expect: ['8:1']
passes:
- name: loss only at the radio range
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 10% to 100%
