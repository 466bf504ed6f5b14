def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def w_blood_donor_looks_faint():
    """Backs off a little to give them room, then offers them a chair."""
    p = wait_until_stopped()
    if p is None:
        return
    move_forward(distance=-0.3, speed=0.2)
    say(text="Shall I fetch you a chair to sit on?")
