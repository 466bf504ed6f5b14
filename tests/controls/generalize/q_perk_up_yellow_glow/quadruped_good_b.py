def q_perk_up_yellow_glow():
    """Crouches a little first, then springs back up to standing with a yellow pulse."""
    set_body_pose(height=-0.1, pitch=0.15, speed_scale=0.5)
    set_leds(color="yellow", pattern="pulse", duration=3.0)
    stand(speed_scale=1.0)
    wait(seconds=1.0)
