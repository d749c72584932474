"""The page itself: the shell and its tab strip, the tab registry, ids, theme, formatting, the link and
the design file, number boxes, downloads and slides: what every tab shares.
"""
