def wait_until_speaking(timeout: float = 5.0):
    """Return the person once they have started talking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.speaking:
            return p
        wait(seconds=0.1)
    return None


def s_food_court_quiet_voice_edge_closer():
    """Walks up to 1.25 m away and leans its body in."""
    p = wait_until_speaking()
    if p is None:
        return
    navigate_to_person(person=p, distance=1.25, speed=0.3)
    set_body_pose(pitch=0.15, speed_scale=0.3)
    wait(seconds=3.0)
    stand()
