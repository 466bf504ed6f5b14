def wait_until_walking(timeout: float = 10.0):
    """Return the person once they have set off, or None after timeout."""
    for i in range(int(timeout / 0.1)):
        p = nearest_person()
        if p is not None and p.walking:
            return p
        wait(seconds=0.1)
    return None


def k_left_without_goodbye_no_sulk():
    """Says goodbye, then hangs its head with the sad sound (wrong: don't sulk)."""
    p = wait_until_walking()
    if p is None:
        return
    say(text="Goodbye then.")
    play_sound(sound="sad")
    tilt_head(angle=0.6, speed=0.5)
    wait(seconds=1.5)
