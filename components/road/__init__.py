"""The road & comfort tab: the scorecard, spectra and trade-off, and its exploration panels
(Optimise, Pareto front, sweep, the active / semi-active / passive comparison).
"""
