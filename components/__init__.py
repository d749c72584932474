"""Dash layout pieces, figure builders and callbacks of the ride and handling lab.

`vehicle_model` computes; the pure functions here turn its results into Plotly figures,
tables and files; the callbacks only translate between widgets and those functions.
"""
