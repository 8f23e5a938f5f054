This is not a robot description.
wheel_radius = 0.15
