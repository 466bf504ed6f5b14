def k_surprised_head_up_then_calm():
    """A confused sound and a white flash as the head jerks up, then a slow settle to straight ahead."""
    play_sound(sound="confused")
    set_light(color="white", duration=0.5)
    tilt_head(angle=-0.5, speed=3.0)
    wait(seconds=1.0)
    look_forward(speed=0.4)
