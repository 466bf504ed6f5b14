def m_proud_head_high_yellow_happy():
    """Yellow LEDs, the happy sound, nose up for three seconds, then standing level."""
    set_leds(color="yellow")
    play_sound(sound="happy")
    set_body_pose(pitch=-0.3)
    wait(seconds=3.0)
    stand()
    leds_off()
