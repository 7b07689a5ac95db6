code: E025
fails:
- name: a text file
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    include "events.txt"
  expect:
  - '7:1'
passes:
- name: a mission file
  files:
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "events.mission"
    events.mission: |
      # no events yet
