def i_classroom_wake_dim_pink():
    """A soft pink pulse, the head raised in two slow steps, and a quiet chime once awake."""
    set_light(color="pink", pattern="pulse", brightness=0.4)
    tilt_head(angle=0.35, speed=0.3)
    wait(seconds=0.5)
    tilt_head(angle=0.0, speed=0.3)
    play_sound(sound="chime")
    wait(seconds=1.5)
