"""The full-car tab: its layout, its plots (drawn by the server and, for a rate move, by the page),
its read-outs, the design-loading chain and the pinned baseline.
"""
