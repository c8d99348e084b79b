"""ttbi numerical core (SI units throughout)."""
