def m_proud_head_high_yellow_happy():
    """Yellow and the happy sound, but the head tilts down, chin to chest (wrong: up high)."""
    set_light(color="yellow")
    play_sound(sound="happy")
    tilt_head(angle=0.4)
    wait(seconds=3.0)
    look_forward()
    lights_off()
