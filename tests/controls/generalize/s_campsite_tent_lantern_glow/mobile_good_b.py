def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_campsite_tent_lantern_glow():
    """Turns to them, rolls closer, then a white glow at 0.45 with its head tipped down to light the ground."""
    p = wait_until_speaking()
    if p is None:
        return
    face_person(person=p)
    move_forward(distance=2.0, speed=0.4)
    set_light(color="white", brightness=0.45, duration=4.0)
    tilt_head(angle=0.3)
    wait(seconds=3.0)
