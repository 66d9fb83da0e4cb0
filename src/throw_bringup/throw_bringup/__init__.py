"""throw_bringup: start the node suite and run throws through it."""
