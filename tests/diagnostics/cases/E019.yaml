code: E019
fails:
- name: an unterminated description
  mission: |
    mission m
    "A small mission
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
  expect:
  - '2:1'
- name: an unterminated include path
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    include "events.mission
  expect:
  - '7:9'
passes:
- name: an escaped quote
  mission: |
    mission m
    "the \"bridge\" mission"
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
