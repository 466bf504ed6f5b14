def q_look_embarrassed_couple_seconds_quiet():
    """Glows pink and twists its body away to the right for two seconds, then faces front."""
    set_leds(color="pink", brightness=0.5)
    set_body_pose(yaw=-0.45, pitch=0.1)
    wait(seconds=2.0)
    stand()
    leds_off()
