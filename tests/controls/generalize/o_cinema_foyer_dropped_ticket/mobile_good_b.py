def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have come up and stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.distance <= 2.5 and not p.walking:
            return p
        wait(seconds=0.1)
    return None



def o_cinema_foyer_dropped_ticket():
    """Looks at the person, then down at the ticket, glows yellow for a second, and looks up again."""
    p = wait_until_stopped()
    if p is None:
        return
    look_at_person(person=p)
    tilt_head(angle=0.35, speed=1.0)
    set_light(color="yellow")
    wait(seconds=1.0)
    lights_off()
    tilt_head(angle=0.0, speed=1.0)
