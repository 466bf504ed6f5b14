def q_perk_up_yellow_glow():
    """Lifts its head but glows orange (wrong: the glow must be yellow)."""
    set_light(color="orange")
    tilt_head(angle=-0.3, speed=2.0)
    wait(seconds=1.5)
    look_forward()
