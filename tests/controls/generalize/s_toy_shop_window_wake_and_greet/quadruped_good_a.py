def s_toy_shop_window_wake_and_greet():
    """Stands up, stretches with a bow and a raised body, then a happy sound."""
    stand(speed_scale=0.4)
    set_body_pose(height=-0.1, pitch=0.3, speed_scale=0.4)
    set_body_pose(height=0.1, pitch=-0.2, speed_scale=0.4)
    stand()
    play_sound(sound="happy")
    wait(seconds=1.0)
