def q_perk_up_yellow_glow():
    """Glows yellow but sinks low and stays down (wrong: that is drooping, not perking up)."""
    set_leds(color="yellow")
    set_body_pose(height=-0.15, pitch=0.25)
    wait(seconds=1.5)
