code: E002
fails:
- name: a NUL byte
  bytes_hex: 6d697373696f6e206d0a000a
  expect:
  - '2:1'
- name: mostly control characters
  bytes_hex: 01020304050607080102030405060708010203040506070801020304050607080102030405060708010203040506070801020304050607080102030405060708
  expect:
  - '1:1'
passes:
- name: tabs and form feeds are text
  mission: "mission m\nradio\trange\t7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at\
    \ hb\n\f\n"
