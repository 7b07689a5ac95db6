code: E021
fails:
- name: two files include each other
  files:
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "other.mission"
    other.mission: |
      include "main.mission"
  expect:
  - other.mission:1:1
- name: a file includes itself
  files:
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "main.mission"
  expect:
  - '7:1'
passes:
- name: a diamond is not a cycle
  files:
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "a.mission"
      include "b.mission"
    a.mission: |
      include "common.mission"
    b.mission: |
      include "common.mission"
    common.mission: |
      relay r1 at (0, 6)
