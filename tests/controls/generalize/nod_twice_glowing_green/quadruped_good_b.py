def nod_twice_glowing_green(pitch: float = 0.35, seconds: float = 4.0):
    """A timed green glow over two deep, slow nods with a dip of the body; it goes out by itself."""
    set_leds(color="green", pattern="wave", brightness=0.9, duration=seconds)
    wait(seconds=0.1)
    for i in range(2):
        set_body_pose(height=-0.04, pitch=pitch, speed_scale=0.5)
        set_body_pose(height=0.0, pitch=0.0, speed_scale=0.5)
