// Placeholder: helper `facerules` writes this section (the face rules of the central scheme
// and the erosion-deposition period). Plain Typst content, headings at level 2 and below.
== The face rules and the erosion–deposition period
_This section is written by the study of the held- and slow-face rules and their effect on the
period of the 16 g/s erosion–deposition waves; it is not part of this build yet._
