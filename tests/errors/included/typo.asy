// Included by include_error_inside.asy.
real scale = 2;
real area = scale * sise;
