code: E703
fails:
- name: an unknown discipline
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network priority fast
  expect: ['8:18']
passes:
- name: mission
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network priority mission
- name: fifo
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network priority fifo
