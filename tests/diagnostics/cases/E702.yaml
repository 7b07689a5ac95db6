code: E702
fails:
- name: loss lower at the radio range than at distance 0
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 40% to 5%
  expect: ['8:1']
- name: decimals compare as numbers
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 10.5% to 10.25%
  expect: ['8:1']
passes:
- name: growing loss
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 5% to 40%
- name: a loss that does not depend on distance
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 20% to 20%
