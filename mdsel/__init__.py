"""mdsel: optimal selection of the motor-reducer unit of servo axes."""

__version__ = "0.1.0"
