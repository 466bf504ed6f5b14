def i_classroom_wake_dim_pink():
    """A soft pink pulse, up halfway, a pause, then fully standing, and a happy sound."""
    set_leds(color="pink", pattern="pulse", brightness=0.45)
    set_body_pose(height=-0.15, speed_scale=0.3)
    wait(seconds=0.5)
    stand(speed_scale=0.3)
    play_sound(sound="happy")
    wait(seconds=1.5)
