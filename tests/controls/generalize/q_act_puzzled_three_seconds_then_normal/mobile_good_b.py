def q_act_puzzled_three_seconds_then_normal():
    """Looks left, pauses, looks right, pauses, then faces front, with a short yellow pulse."""
    set_light(color="yellow", pattern="pulse", duration=3.0)
    pan_head(angle=0.5, speed=1.0)
    wait(seconds=0.8)
    pan_head(angle=-0.5, speed=1.0)
    wait(seconds=0.8)
    look_forward(speed=1.0)
    lights_off()
