// `(T) e` needs a type between the parentheses.
real speed = 2, t = 3;
write((speed) t);
