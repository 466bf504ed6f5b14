def wait_until_stopped(timeout: float = 10.0):
    """Return the person once they have come up and stopped in front, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and not p.walking and p.distance < 2.5:
            return p
        wait(seconds=0.1)
    return None

def u_magician_asks_for_a_number():
    """Plays along with a confused sound, then gives the number 3 in digits."""
    p = wait_until_stopped()
    if p is None:
        return
    face_person(person=p)
    play_sound(sound="confused")
    wait(seconds=1.0)
    say(text="My number is 3.")
