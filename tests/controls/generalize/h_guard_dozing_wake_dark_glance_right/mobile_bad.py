def h_guard_dozing_wake_dark_glance_right():
    """Wakes up with a chime before glancing right (wrong: without a sound)."""
    play_sound(sound="chime")
    tilt_head(angle=0.0, speed=0.3)
    pan_head(angle=-0.7, speed=1.0)
    wait(seconds=1.0)
    pan_head(angle=0.0, speed=1.0)
