def s_toy_shop_window_wake_and_greet():
    """Chimes first, still asleep, and only then wakes (wrong order)."""
    play_sound(sound="chime")
    wait(seconds=1.0)
    tilt_head(angle=0.0, speed=0.5)
