"""The quarter-car tab: its layout and callbacks."""
