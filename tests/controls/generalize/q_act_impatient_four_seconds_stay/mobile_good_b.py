def q_act_impatient_four_seconds_stay():
    """Blinks orange for four seconds while tapping its head with quick little nods."""
    set_light(color="orange", pattern="blink", duration=4.0)
    for i in range(4):
        tilt_head(angle=0.2, speed=3.0)
        tilt_head(angle=0.0, speed=3.0)
        wait(seconds=0.7)
