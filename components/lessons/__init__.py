"""The lessons bar: the steps as data and the bar's layout and callbacks."""
