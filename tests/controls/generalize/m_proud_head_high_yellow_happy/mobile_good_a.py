def m_proud_head_high_yellow_happy():
    """Yellow on, the happy sound, head up high for three seconds, then back down and dark."""
    set_light(color="yellow")
    play_sound(sound="happy")
    tilt_head(angle=-0.4)
    wait(seconds=3.0)
    look_forward()
    lights_off()
