"""Animated mode shapes of the full car and the quarter car."""
