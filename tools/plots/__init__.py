"""Footprint plots: each module is a function writing a PNG and a script (see README, "Report and plots")."""
