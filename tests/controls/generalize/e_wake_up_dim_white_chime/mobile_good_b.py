def e_wake_up_dim_white_chime():
    """Lift the head slowly in two stages, glow softly with a timed light, chime once it has gone out."""
    tilt_head(angle=0.3, speed=0.4)
    tilt_head(angle=0.0, speed=0.4)
    set_light(color="white", pattern="pulse", brightness=0.5, duration=2.0)
    wait(seconds=2.3)
    play_sound(sound="chime")
    wait(seconds=0.5)
