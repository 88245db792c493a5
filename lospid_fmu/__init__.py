"""Line-of-sight guidance with PID autopilots: a classic baseline to compare ARC with."""
