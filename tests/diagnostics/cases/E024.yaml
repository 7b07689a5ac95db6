code: E024
fails:
- name: an included path is a directory
  files:
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "parts/events.mission"
    parts/events.mission: |
      include "dir.mission"
    parts/dir.mission/x.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
  expect:
  - parts/events.mission:1:1
passes:
- name: a readable included file
  files:
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "parts/events.mission"
    parts/events.mission: |
      at step 2: abort u1
