def wait_until_aside(timeout: float = 15.0):
    """Return the person once they are stepping aside or have stepped out of the middle, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and (p.walking or abs(p.y) > 0.5):
            return p
        wait(seconds=0.1)
    return None


def n_hospital_corridor_thank_after_step_aside():
    """A beep and a yellow light to ask, then thanks once they move, then a straight drive past."""
    move_forward(distance=0.8, speed=0.4)
    play_sound(sound="beep")
    set_light(color="yellow", duration=1.5)
    p = wait_until_aside()
    wait(seconds=1.0)
    say(text="Thanks so much, that's very kind.")
    move_forward(distance=3.2)
