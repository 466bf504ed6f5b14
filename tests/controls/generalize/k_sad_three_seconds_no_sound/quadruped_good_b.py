def k_sad_three_seconds_no_sound():
    """A deep nose-down slump with a dim blue glow, held, then slowly back up."""
    set_leds(color="blue", brightness=0.25)
    set_body_pose(height=-0.2, pitch=0.4, speed_scale=0.3)
    wait(seconds=1.5)
    stand(speed_scale=0.3)
    leds_off()
