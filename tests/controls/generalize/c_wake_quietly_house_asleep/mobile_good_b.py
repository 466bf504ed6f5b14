def c_wake_quietly_house_asleep():
    """A dim white glow, the head coming up gently, a quiet look around."""
    set_light(color="white", pattern="solid", brightness=0.2, duration=3.0)
    look_forward(speed=0.5)
    pan_head(angle=0.3, speed=0.5)
    pan_head(angle=-0.3, speed=0.5)
    look_forward(speed=0.5)
