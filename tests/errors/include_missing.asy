// An include that names no file, and one that is not at the top level.
include "no_such_config.asy";
if (true) {
  include "included/typo.asy";
}
