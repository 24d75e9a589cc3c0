// Included by includes.asy; its own include is relative to this file.
real unit = 2.5;
include "step.asy";
