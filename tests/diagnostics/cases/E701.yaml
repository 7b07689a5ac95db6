code: E701
fails:
- name: a percentage above 100
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 5% to 140%
  expect: ['8:20']
- name: a negative percentage
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss -5% to 40%
  expect: ['8:14']
- name: a decimal above 100
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 5% to 100.5%
  expect: ['8:20']
- name: spaces inside a percentage
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 5 % to 40%
  expect: ['8:14']
passes:
- name: integers and decimals within 0..100
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 0% to 100%
- name: a decimal point
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network loss 2.5% to 40.05%
