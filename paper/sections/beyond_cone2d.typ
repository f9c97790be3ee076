// Placeholder: helper `cone2d` writes this section (chapter-4 future work: steady axisymmetric
// solutions and the 2-D cone model). Plain Typst content, headings at level 2 and below.
== Beyond the thesis: steady axisymmetric solutions and a 2-D cone model
_This section is written by the chapter-4 extension (steady axisymmetric solutions and the 2-D
cone model); it is not part of this build yet._
