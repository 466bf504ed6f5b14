def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_garden_group_photo_hold_pose():
    """A playful lean with a green glow, held for three seconds, then stands tall again."""
    p = wait_until_stopped()
    if p is None:
        return
    set_body_pose(height=-0.1, roll=0.2)
    set_leds(color="green")
    wait(seconds=3.0)
    leds_off()
    stand()
