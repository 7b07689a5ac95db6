code: E022
fails:
- name: an absolute path
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    include "/etc/passwd.mission"
  expect:
  - '7:1'
- name: a path that climbs out of the project
  files:
    proj/main.mission: |
      x
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "../outside.mission"
  expect:
  - '7:1'
passes:
- name: a path into a subdirectory
  files:
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "parts/relays.mission"
    parts/relays.mission: |
      relay r1 at (0, 6)
