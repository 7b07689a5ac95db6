code: E016
fails:
- name: missing colon
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    at step 2 abort u1
  expect:
  - '7:11'
- name: missing step number
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    at step: abort u1
  expect:
  - '7:8'
- name: missing step keyword
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    at 2: abort u1
  expect:
  - '7:4'
- name: unknown event word
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    at step 2: explode u1
  expect:
  - '7:12'
- name: divert without to
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    at step 2: divert u1 (3, 0)
  expect:
  - '7:22'
passes:
- name: well-formed events
  mission: |
    mission m
    radio range 7
    move range 3
    base hb at (0, 0)
    target t1 at (3, 0)
    uav u1 at hb
    relay r1 at (0, 6)
    at step 2: fail r1
    at step 3: repair r1
    at step 4: divert u1 to t1
    at step 5: block hb -- t1
    at step 6: unblock hb -- t1
    at step 7: abort u1
