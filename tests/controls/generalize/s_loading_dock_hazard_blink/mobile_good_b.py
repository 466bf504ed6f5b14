def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_loading_dock_hazard_blink():
    """A yellow pulse while it turns and drives towards them in two legs, stopping well clear."""
    p = wait_until_speaking()
    if p is None:
        return
    face_person(person=p)
    set_light(color="yellow", pattern="pulse")
    move_forward(distance=1.0, speed=0.4)
    move_forward(distance=0.8, speed=0.4)
    lights_off()
