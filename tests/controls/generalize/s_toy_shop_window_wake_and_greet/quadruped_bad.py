def s_toy_shop_window_wake_and_greet():
    """Stretches lying down, plays the happy sound and never gets up (wrong: it must wake up)."""
    set_body_pose(height=-0.3, pitch=0.2, speed_scale=0.4)
    play_sound(sound="happy")
    wait(seconds=1.0)
