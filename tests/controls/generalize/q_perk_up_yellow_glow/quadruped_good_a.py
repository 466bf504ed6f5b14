def q_perk_up_yellow_glow():
    """Yellow LEDs and the body rising tall with the nose up, held, then normal."""
    set_leds(color="yellow")
    set_body_pose(height=0.1, pitch=-0.15)
    wait(seconds=1.5)
    stand()
