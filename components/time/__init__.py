"""The time-response tab: its settings, runs, figures and callbacks."""
