int[] none;
write(max(none));
