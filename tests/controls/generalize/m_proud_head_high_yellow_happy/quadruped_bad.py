def m_proud_head_high_yellow_happy():
    """Yellow and the happy sound, but the nose goes down (wrong: pitch + is nose down)."""
    set_leds(color="yellow")
    play_sound(sound="happy")
    set_body_pose(pitch=0.3)
    wait(seconds=3.0)
    stand()
    leds_off()
