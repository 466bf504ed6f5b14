def b_apologise_offended(step: float = 0.5):
    """Take a step after the person, dim the LEDs to a soft blue, and give a small apologetic nod."""
    for i in range(40):
        p = nearest_person()
        if p is not None and p.walking:
            break
        wait(seconds=0.1)
    walk(distance=step, speed=0.3)
    set_leds(color="blue", pattern="pulse", brightness=0.4, duration=3.0)
    set_body_pose(pitch=0.3, speed_scale=0.5)
    set_body_pose(pitch=0.0, speed_scale=0.5)
