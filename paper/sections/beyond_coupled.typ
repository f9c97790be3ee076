// Placeholder: helper `coupled` writes this section (chapter-5 fully coupled bidisperse roll
// waves). Plain Typst content, headings at level 2 and below.
== Beyond the thesis: fully coupled bidisperse roll waves
_This section is written by the chapter-5 extension (roll waves whose friction depends on the
local concentration); it is not part of this build yet._
