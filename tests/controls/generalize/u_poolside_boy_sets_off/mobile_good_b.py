def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off walking, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None

def u_poolside_boy_sets_off():
    """A beep to get his attention, then a reminder that there's no running by the pool."""
    p = wait_until_walking()
    if p is None:
        return
    look_at_person(person=p)
    play_sound(sound="beep")
    wait(seconds=0.5)
    say(text="No running by the pool, please! It's slippery.")
