def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def w_play_area_child_asks_for_a_spin():
    """Says 'watch this', spins once to the right, then turns back to the child."""
    p = wait_until_stopped()
    if p is None:
        return
    say(text="Watch this!")
    rotate(angle=-6.283, speed=1.5)
    q = nearest_person()
    if q is not None:
        face_person(person=q)
