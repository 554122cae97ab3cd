"""Physics core: pure, vectorised, SI floats only. No I/O, no plotting, no units."""
