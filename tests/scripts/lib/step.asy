// Included twice by includes.asy (once through config.asy): its text runs each time.
count += 1;
write("step", count);
