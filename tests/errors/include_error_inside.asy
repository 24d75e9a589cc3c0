// The error is in the included file: the diagnostic shows that file.
real before = 1;
include "included/typo";
