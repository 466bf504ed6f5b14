def s_toy_shop_window_wake_and_greet():
    """Wakes with a warm light coming up, stretches its head back, then a chime."""
    set_light(color="orange", brightness=0.3, duration=3.0)
    tilt_head(angle=0.0, speed=0.3)
    tilt_head(angle=-0.5, speed=0.5)
    tilt_head(angle=0.0, speed=0.5)
    play_sound(sound="chime")
    wait(seconds=1.0)
