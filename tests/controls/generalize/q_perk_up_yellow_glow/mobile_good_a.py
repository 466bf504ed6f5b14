def q_perk_up_yellow_glow():
    """A yellow glow as the head lifts up brightly, held, then back to level."""
    set_light(color="yellow")
    tilt_head(angle=-0.3, speed=2.0)
    wait(seconds=1.5)
    look_forward()
