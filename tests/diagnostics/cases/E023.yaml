code: E023
fails:
- name: includes nested 17 deep
  files:
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "f1.mission"
    f1.mission: |
      # level 1
      include "f2.mission"
    f2.mission: |
      # level 2
      include "f3.mission"
    f3.mission: |
      # level 3
      include "f4.mission"
    f4.mission: |
      # level 4
      include "f5.mission"
    f5.mission: |
      # level 5
      include "f6.mission"
    f6.mission: |
      # level 6
      include "f7.mission"
    f7.mission: |
      # level 7
      include "f8.mission"
    f8.mission: |
      # level 8
      include "f9.mission"
    f9.mission: |
      # level 9
      include "f10.mission"
    f10.mission: |
      # level 10
      include "f11.mission"
    f11.mission: |
      # level 11
      include "f12.mission"
    f12.mission: |
      # level 12
      include "f13.mission"
    f13.mission: |
      # level 13
      include "f14.mission"
    f14.mission: |
      # level 14
      include "f15.mission"
    f15.mission: |
      # level 15
      include "f16.mission"
    f16.mission: |
      # level 16
      include "f17.mission"
    f17.mission: |
      # level 17
      relay r1 at (0, 6)
  expect:
  - f16.mission:2:1
passes:
- name: includes nested 16 deep
  files:
    main.mission: |
      mission m
      radio range 7
      move range 3
      base hb at (0, 0)
      target t1 at (3, 0)
      uav u1 at hb
      include "f1.mission"
    f1.mission: |
      # level 1
      include "f2.mission"
    f2.mission: |
      # level 2
      include "f3.mission"
    f3.mission: |
      # level 3
      include "f4.mission"
    f4.mission: |
      # level 4
      include "f5.mission"
    f5.mission: |
      # level 5
      include "f6.mission"
    f6.mission: |
      # level 6
      include "f7.mission"
    f7.mission: |
      # level 7
      include "f8.mission"
    f8.mission: |
      # level 8
      include "f9.mission"
    f9.mission: |
      # level 9
      include "f10.mission"
    f10.mission: |
      # level 10
      include "f11.mission"
    f11.mission: |
      # level 11
      include "f12.mission"
    f12.mission: |
      # level 12
      include "f13.mission"
    f13.mission: |
      # level 13
      include "f14.mission"
    f14.mission: |
      # level 14
      include "f15.mission"
    f15.mission: |
      # level 15
      include "f16.mission"
    f16.mission: |
      # level 16
      relay r1 at (0, 6)
