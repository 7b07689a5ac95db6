code: E007
fails:
- name: an escape sequence in the description
  mission: "mission m \"the \e[31mred team\"\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
  expect:
  - '1:16'
- name: a form feed inside a string
  mission: "mission m \"page\fbreak\"\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
  expect:
  - '1:16'
- name: a bidirectional override in a comment
  mission: "mission m\nradio range 7 # \u202e evil\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
  expect:
  - '2:17'
- name: a noncharacter
  mission: "mission m \"x\uffff\"\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
  expect:
  - '1:13'
- name: an operating-system command in an include path
  mission: "mission m\ninclude \"\e]0;title\a.mission\"\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
  expect:
  - '2:10'
passes:
- name: tabs, CR LF line ends and a form feed between statements
  mission: "mission m \"a\ttab\"\r\nradio range 7\r\n\f\nmove\frange 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
- name: a quote and a form feed in a comment
  mission: "mission m\n# say \"hi\f\nradio range 7\nmove range 3\nbase hb at (0, 0)\ntarget t1 at (3, 0)\nuav u1 at hb\n"
