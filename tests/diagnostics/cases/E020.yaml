code: E020
fails:
- name: a missing included file
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    include "missing.mission"
  expect:
  - '7:1'
- name: a missing file included from a subdirectory
  files:
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "sub/events.mission"
    sub/events.mission: |
      include "more.mission"
  expect:
  - sub/events.mission:1:1
passes:
- name: the included file exists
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
      at step 2: abort u1
