def s_toy_shop_window_wake_and_greet():
    """Lifts its head slowly, stretches it up and from side to side, then a happy sound."""
    tilt_head(angle=0.0, speed=0.4)
    tilt_head(angle=-0.4, speed=0.6)
    pan_head(angle=0.6, speed=0.8)
    pan_head(angle=-0.6, speed=0.8)
    look_forward(speed=0.8)
    play_sound(sound="happy")
    wait(seconds=1.0)
