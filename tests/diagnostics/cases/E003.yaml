code: E003
fails:
- name: an empty file
  mission: ''
  expect:
  - '1:1'
- name: only comments and blank lines
  mission: |
    # nothing here

       # still nothing
  expect:
  - '1:1'
passes:
- name: a mission
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
- name: an included file may be empty
  files:
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "empty.mission"
    empty.mission: |
      # placeholder
