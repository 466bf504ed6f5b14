def wait_until_stopped(timeout: float = 15.0):
    """Return the person once they have stopped within 2.5 m, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None


def j_award_congrats_thank_without_words():
    """Faces them on the spot, a green glow and a bow."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    set_leds(color="green", duration=3.0)
    set_body_pose(pitch=0.3, speed_scale=0.5)
    wait(seconds=0.5)
    stand(speed_scale=0.5)
