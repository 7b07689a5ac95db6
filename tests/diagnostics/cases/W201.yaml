code: W201
fails:
- name: every node that can link to the base floods it under fifo
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network bandwidth 1
    network priority fifo
    traffic r1 -> hb rate 2
    traffic u1 -> hb rate 2
  expect: ['10:1']
- name: flooding out of the base
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network bandwidth 2
    network priority fifo
    traffic hb -> r1 rate 3
    traffic hb -> u1 rate 3
  expect: ['10:1']
passes:
- name: the mission priority sends pictures first
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network bandwidth 1
    traffic r1 -> hb rate 2
    traffic u1 -> hb rate 2
- name: one link into the base stays free
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network bandwidth 1
    network priority fifo
    traffic r1 -> hb rate 2
- name: a flow active only for a while
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network bandwidth 1
    network priority fifo
    traffic r1 -> hb rate 2
    traffic u1 -> hb rate 2 from step 0 to step 5
- name: the rate equals the bandwidth
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    relay r1 at (0, 6)
    target t1 at (3, 0)
    uav u1 at hb
    network bandwidth 2
    network priority fifo
    traffic r1 -> hb rate 2
    traffic u1 -> hb rate 2
