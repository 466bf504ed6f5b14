def m_proud_head_high_yellow_happy():
    """The head lifts slowly first, a softer yellow glow, the happy sound in the middle of the hold."""
    tilt_head(angle=-0.3, speed=0.8)
    set_light(color="yellow", brightness=0.8)
    wait(seconds=1.0)
    play_sound(sound="happy")
    wait(seconds=1.8)
    tilt_head(angle=0.0, speed=0.8)
    lights_off()
